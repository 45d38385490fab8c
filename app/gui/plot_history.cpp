#include "app/gui/plot_history.hpp"

#include <algorithm>
#include <stdexcept>

namespace pushsim::app {

PlotHistory::PlotHistory(std::vector<std::string> channel_names, std::size_t capacity)
    : names_(std::move(channel_names)), capacity_(capacity) {
  if (capacity == 0) throw std::invalid_argument("PlotHistory: capacity must be > 0");
  t_.resize(capacity);
  data_.resize(capacity * names_.size());
}

int PlotHistory::channel(const std::string& name) const {
  const auto it = std::find(names_.begin(), names_.end(), name);
  return it == names_.end() ? -1 : static_cast<int>(it - names_.begin());
}

void PlotHistory::append(double t, const float* values) {
  t_[head_] = t;
  std::copy(values, values + names_.size(), data_.begin() + head_ * names_.size());
  head_ = (head_ + 1) % capacity_;
  count_ = std::min(count_ + 1, capacity_);
}

void PlotHistory::clear() {
  head_ = 0;
  count_ = 0;
}

void PlotHistory::copy(const std::vector<int>& channels, double window, PlotSeries& out) const {
  out.t.clear();
  out.values.resize(channels.size());
  for (std::vector<float>& v : out.values) v.clear();
  if (count_ == 0) return;
  const std::size_t oldest = (head_ + capacity_ - count_) % capacity_;
  const double newest_t = t_[(head_ + capacity_ - 1) % capacity_];
  // skip what is older than the window
  std::size_t first = 0;
  while (first < count_ && t_[(oldest + first) % capacity_] < newest_t - window) ++first;
  const std::size_t n = count_ - first;
  const std::size_t stride = names_.size();
  out.t.reserve(n);
  for (std::size_t k = 0; k < n; ++k) out.t.push_back(static_cast<float>(t_[(oldest + first + k) % capacity_]));
  for (std::size_t c = 0; c < channels.size(); ++c) {
    const int ch = channels[c];
    if (ch < 0 || static_cast<std::size_t>(ch) >= stride) {
      throw std::out_of_range("PlotHistory::copy: no channel " + std::to_string(ch));
    }
    std::vector<float>& v = out.values[c];
    v.reserve(n);
    for (std::size_t k = 0; k < n; ++k) v.push_back(data_[((oldest + first + k) % capacity_) * stride + ch]);
  }
}

}  // namespace pushsim::app
