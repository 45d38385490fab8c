#pragma once
// A long session's figures over time, for --stats: a soak asks whether memory and frame time
// stay flat, which whole-session medians cannot say. One sample per period of wall time.
#include <vector>

namespace pushsim::app {

struct TimelineSample {
  double wall_s = 0.0;          // end of the period, since the first frame [s]
  int frames = 0;               // frames in the period
  double frame_ms_median = 0.0; // [ms]
  double frame_ms_p95 = 0.0;    // [ms]
  double rss_mb = 0.0;          // resident memory at the period's end [MB]
  double sim_time = 0.0;        // the session's simulated time then [s]
};

class SessionTimeline {
 public:
  /// @throws std::invalid_argument if `period_s` is not positive
  explicit SessionTimeline(double period_s = 60.0);
  /// A frame that took `frame_s`, started at `wall_s` since the first frame. Reads the
  /// resident memory once a period.
  void addFrame(double wall_s, double frame_s, double sim_time);
  const std::vector<TimelineSample>& samples() const { return samples_; }

 private:
  void close(double wall_end, double sim_time);
  double period_s_;
  double next_end_s_;
  std::vector<double> frame_ms_;  // the open period's frames
  std::vector<TimelineSample> samples_;
};

/// This process's resident memory [MB] (Linux /proc/self/statm), 0 if it cannot be read.
double residentMegabytes();

}  // namespace pushsim::app
