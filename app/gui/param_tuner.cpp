#include "app/gui/param_tuner.hpp"

#include <chrono>

namespace pushsim::app {

ParamTuner::ParamTuner(std::function<void(PreparedChange)> deliver)
    : deliver_(std::move(deliver)), thread_([this] { run(); }) {}

ParamTuner::~ParamTuner() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
    pending_.reset();
  }
  wake_.notify_all();
  thread_.join();
}

void ParamTuner::request(std::shared_ptr<const SimLoop> loop, std::uint64_t generation,
                         std::uint64_t serial, control::ParamValues params) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    pending_ = Request{std::move(loop), generation, serial, std::move(params)};
    status_.busy = true;
  }
  wake_.notify_all();
}

TunerStatus ParamTuner::status() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return status_;
}

void ParamTuner::run() {
  std::unique_lock<std::mutex> lock(mutex_);
  while (true) {
    wake_.wait(lock, [this] { return stop_ || pending_.has_value(); });
    if (stop_) return;
    Request r = std::move(*pending_);
    pending_.reset();
    lock.unlock();

    PreparedChange change;
    std::string error;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      // prepareParams is const and may run while the physics thread ticks (controller.hpp)
      change.update = r.loop->controller().prepareParams(r.params);
    } catch (const std::exception& e) {
      error = e.what();
    }
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (error.empty()) {
      change.generation = r.generation;
      change.serial = r.serial;
      change.params = std::move(r.params);
      deliver_(std::move(change));
    }
    r.loop.reset();  // the loop may end here if the session moved on

    lock.lock();
    status_.last_done = r.serial;
    status_.error = error;
    status_.last_seconds = seconds;
    status_.busy = pending_.has_value();
  }
}

}  // namespace pushsim::app
