#include "engine/render/frame_pipeline.hpp"

#include <stdexcept>
#include <utility>

namespace pushsim::engine {

FramePipeline::FramePipeline(Deliver deliver, int resolve_threads)
    : deliver_(std::move(deliver)), resolve_threads_(resolve_threads) {
  if (!deliver_) throw std::invalid_argument("FramePipeline: no deliver function");
  if (resolve_threads_ < 1) throw std::invalid_argument("FramePipeline: resolve_threads must be >= 1");
  worker_ = std::thread([this] { run(); });
}

FramePipeline::~FramePipeline() {
  {
    std::unique_lock lock(mutex_);
    waitIdle(lock);
    stop_ = true;
  }
  cv_.notify_all();
  worker_.join();
}

void FramePipeline::waitIdle(std::unique_lock<std::mutex>& lock) {
  cv_.wait(lock, [this] { return !busy_; });
}

void FramePipeline::rethrow(std::unique_lock<std::mutex>& lock) {
  if (!error_) return;
  std::exception_ptr e = error_;
  lock.unlock();
  std::rethrow_exception(e);
}

void FramePipeline::push(RawFrame& raw, int copies) {
  std::unique_lock lock(mutex_);
  waitIdle(lock);
  rethrow(lock);
  std::swap(job_, raw);
  copies_ = copies;
  busy_ = true;
  lock.unlock();
  cv_.notify_all();
}

void FramePipeline::finish() {
  std::unique_lock lock(mutex_);
  waitIdle(lock);
  rethrow(lock);
}

long FramePipeline::delivered() const {
  std::lock_guard lock(mutex_);
  return delivered_;
}

void FramePipeline::run() {
  std::unique_lock lock(mutex_);
  for (;;) {
    cv_.wait(lock, [this] { return busy_ || stop_; });
    if (!busy_) return;  // stop_ and nothing left
    lock.unlock();
    std::exception_ptr error;
    try {
      resolveRawFrame(job_, image_, luma_, resolve_threads_);
      deliver_(image_, copies_);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    if (error && !error_) error_ = error;
    if (!error) ++delivered_;
    busy_ = false;
    cv_.notify_all();
  }
}

}  // namespace pushsim::engine
