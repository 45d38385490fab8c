#include "app/gui/session_timeline.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

namespace pushsim::app {
namespace {

double quantile(std::vector<double>& v, double p) {
  if (v.empty()) return 0.0;
  const auto k = std::min(v.size() - 1, static_cast<std::size_t>(p * static_cast<double>(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace

SessionTimeline::SessionTimeline(double period_s) : period_s_(period_s), next_end_s_(period_s) {
  if (!(period_s > 0.0)) throw std::invalid_argument("SessionTimeline: the period must be > 0 [s]");
}

void SessionTimeline::addFrame(double wall_s, double frame_s, double sim_time) {
  // a frame that starts past the period's end closes it (and any empty ones after it)
  while (wall_s >= next_end_s_) {
    if (!frame_ms_.empty()) close(next_end_s_, sim_time);
    next_end_s_ += period_s_;
  }
  frame_ms_.push_back(1e3 * frame_s);
}

void SessionTimeline::close(double wall_end, double sim_time) {
  TimelineSample s;
  s.wall_s = wall_end;
  s.frames = static_cast<int>(frame_ms_.size());
  s.frame_ms_median = quantile(frame_ms_, 0.5);
  s.frame_ms_p95 = quantile(frame_ms_, 0.95);
  s.rss_mb = residentMegabytes();
  s.sim_time = sim_time;
  samples_.push_back(s);
  frame_ms_.clear();
}

double residentMegabytes() {
  std::ifstream statm("/proc/self/statm");
  long size = 0;
  long resident = 0;
  if (!(statm >> size >> resident)) return 0.0;
  return static_cast<double>(resident) * static_cast<double>(sysconf(_SC_PAGESIZE)) / 1e6;
}

}  // namespace pushsim::app
