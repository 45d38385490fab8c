#include "app/gui/session_timeline.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <vector>

namespace pushsim::app {
namespace {

TEST(SessionTimeline, OneSamplePerPeriodWithItsFramesMedianAndTheMemory) {
  SessionTimeline timeline(1.0);
  // 10 ms frames for 1 s, then 30 ms frames for 1 s, then a pause of 3 s, then one frame
  double t = 0.0;
  for (int i = 0; i < 100; ++i, t += 0.01) timeline.addFrame(t, 0.01, 0.5 * t);
  for (int i = 0; i < 34; ++i, t += 0.03) timeline.addFrame(t, 0.03, 0.5 * t);
  timeline.addFrame(t + 3.0, 3.0, 0.5 * t);
  const std::vector<TimelineSample>& s = timeline.samples();
  ASSERT_EQ(s.size(), 2u);  // the periods without a frame give no sample; the open one none yet
  EXPECT_DOUBLE_EQ(s[0].wall_s, 1.0);
  EXPECT_EQ(s[0].frames, 100);
  EXPECT_NEAR(s[0].frame_ms_median, 10.0, 1e-9);
  EXPECT_DOUBLE_EQ(s[1].wall_s, 2.0);
  EXPECT_EQ(s[1].frames, 34);
  EXPECT_NEAR(s[1].frame_ms_p95, 30.0, 1e-9);
  EXPECT_GT(s[1].rss_mb, 1.0);
  EXPECT_GT(s[1].sim_time, 0.5);
  EXPECT_THROW(SessionTimeline(0.0), std::invalid_argument);
}

TEST(SessionTimeline, ResidentMemoryGrowsWithWhatIsTouched) {
  const double before = residentMegabytes();
  std::vector<char> block(64 << 20, 1);  // 67 MB, every page written
  const double after = residentMegabytes();
  EXPECT_GT(after - before, 50.0) << before << " -> " << after;
  EXPECT_EQ(block[12345], 1);
}

}  // namespace
}  // namespace pushsim::app
