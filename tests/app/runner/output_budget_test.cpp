// The estimate of what a run writes, against what a run writes; and the refusals, which name the
// keys that set the size.
#include "app/runner/output_budget.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "app/runner/headless_run.hpp"
#include "app/runner/tick_log.hpp"
#include "engine/scenario/scenario_loader.hpp"
#include "tests/support/temp_dir.hpp"

namespace pushsim::app {
namespace {

using pushsim::testing::readFile;
using pushsim::testing::sourcePath;
using pushsim::testing::TempDir;

std::string refusal(const engine::Scenario& s, const OutputEstimate& e, const OutputLimits& limits = {}) {
  try {
    checkOutputBudget(s, e, ".", "", false, limits);
  } catch (const std::invalid_argument& err) {
    return err.what();
  }
  return "";
}

TEST(OutputBudget, TheLogEstimateIsTheRowsAndSizeARunWrites) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/lqr_push_double_support.yaml"));
  s.duration = 0.75;
  s.output.log_every = 4;
  SimLoop loop(s);
  const OutputEstimate e = estimateOutputs(s, static_cast<long>(logColumns(loop).size()), std::nullopt);
  const TempDir dir;
  RunOptions options;
  options.out_dir = dir.path();
  runHeadless(loop, options);
  const std::string log = readFile((dir.path() / "log.csv").string());
  const long lines = static_cast<long>(std::count(log.begin(), log.end(), '\n'));
  EXPECT_EQ(e.log_rows, lines - 1);  // the header
  EXPECT_EQ(e.log_rows, 187);        // ticks 4, 8, ..., 748
  const double body = static_cast<double>(log.size() - log.find('\n') - 1);
  EXPECT_NEAR(e.log_bytes / body, 1.0, 0.15) << "measured " << body / (e.log_rows * e.log_columns) << " bytes a value";
  EXPECT_EQ(e.video_frames, 0);

  s.output.log = false;
  EXPECT_EQ(estimateOutputs(s, e.log_columns, std::nullopt).log_bytes, 0.0);
}

TEST(OutputBudget, AVideoCountsTheFrameOfTimeZeroAndOneEveryPeriod) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  s.duration = 2.0;
  const OutputEstimate e = estimateOutputs(s, 10, VideoPlan{30.0, 640, 360, true});
  EXPECT_EQ(e.video_frames, 61);
  EXPECT_DOUBLE_EQ(e.video_pixels, 61.0 * 640 * 360);
  EXPECT_DOUBLE_EQ(e.frame_bytes, e.video_pixels * kPngBytesPerPixel);
  EXPECT_EQ(estimateOutputs(s, 10, VideoPlan{30.0, 640, 360, false}).frame_bytes, 0.0);
}

TEST(OutputBudget, RefusalsNameTheKeysAndTheEstimateUnlessAllowed) {
  engine::Scenario s = engine::loadScenario(sourcePath("scenarios/stand.yaml"));
  // 10^7 rows at 37 joints' worth of columns
  s.duration = 1e4;
  OutputEstimate log = estimateOutputs(s, 222, std::nullopt);
  EXPECT_EQ(log.log_rows, 10000000);
  const std::string m = refusal(s, log);
  for (const char* key : {"stand.yaml", "duration 1e+04 s", "world.dt 0.001", "output.log_every 1",
                          "10000000 log rows of 222 columns", "37.7 GB", "--allow-large"}) {
    EXPECT_NE(m.find(key), std::string::npos) << key << " in: " << m;
  }
  EXPECT_NO_THROW(checkOutputBudget(s, log, ".", "", true));

  // an hour of 4K at 30 fps, without a log
  s.duration = 3600.0;
  s.output.log = false;
  const OutputEstimate video = estimateOutputs(s, 222, VideoPlan{30.0, 3840, 2160, false});
  const std::string v = refusal(s, video);
  for (const char* key : {"--fps, --width, --height", "108001 frames", "8.96e+11 pixels", "--allow-large"}) {
    EXPECT_NE(v.find(key), std::string::npos) << key << " in: " << v;
  }
  // within the limits: nothing to say
  s.duration = 10.0;
  EXPECT_EQ(refusal(s, estimateOutputs(s, 222, VideoPlan{30.0, 1280, 720, true})), "");

  // more than the disk holds, by a limit set beyond it
  s.output.log = true;
  s.duration = 1e6;
  OutputLimits unlimited;
  unlimited.log_bytes = 1e30;
  const std::string disk = refusal(s, estimateOutputs(s, 222, std::nullopt), unlimited);
  EXPECT_NE(disk.find("--out: '.': log.csv would take about"), std::string::npos) << disk;
  EXPECT_NE(disk.find("free; pass --allow-large"), std::string::npos) << disk;
}

}  // namespace
}  // namespace pushsim::app
