#pragma once
// The last seconds of a set of signals, for live plots: a ring buffer of samples, each a
// time and one float per channel. Fixed capacity, so appending never allocates.
#include <cstddef>
#include <string>
#include <vector>

namespace pushsim::app {

/// Time-ordered copies of some channels, as the plot widget draws them.
struct PlotSeries {
  std::vector<float> t;                    // [s]
  std::vector<std::vector<float>> values;  // one vector per requested channel, as long as t
};

class PlotHistory {
 public:
  /// @throws std::invalid_argument if capacity is 0.
  PlotHistory(std::vector<std::string> channel_names, std::size_t capacity);

  const std::vector<std::string>& channelNames() const { return names_; }
  /// The channel with this name, or -1.
  int channel(const std::string& name) const;
  std::size_t size() const { return count_; }
  std::size_t capacity() const { return capacity_; }

  /// Appends one sample; `values` holds channelNames().size() floats. Overwrites the oldest
  /// sample when full.
  void append(double t, const float* values);
  /// Forgets every sample.
  void clear();

  /// The samples of the last `window` seconds (before the newest sample) of `channels`
  /// (indices), oldest first. Reuses the vectors of `out`.
  void copy(const std::vector<int>& channels, double window, PlotSeries& out) const;

 private:
  std::vector<std::string> names_;
  std::size_t capacity_;
  std::size_t head_ = 0;   // where the next sample goes
  std::size_t count_ = 0;
  std::vector<double> t_;
  std::vector<float> data_;  // capacity x channels, row-major
};

}  // namespace pushsim::app
