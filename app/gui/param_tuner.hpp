#pragma once
// Prepares controller parameter changes on a background thread (new LQR gains take tens of
// milliseconds), so that the simulation never stops while a slider moves. Only the newest
// request matters: one arriving while another is being prepared replaces any request still
// waiting. A prepared change is handed to `deliver`, which queues it for the physics thread
// to apply between two ticks (SimLoop::applyControllerUpdate).
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "app/runner/sim_loop.hpp"

namespace pushsim::app {

struct PreparedChange {
  std::uint64_t generation = 0;  // of the loop it was prepared for
  std::uint64_t serial = 0;      // of the request
  control::ParamValues params;
  control::Controller::ParamUpdate update;
};

struct TunerStatus {
  bool busy = false;             // a request is waiting or being prepared
  std::uint64_t last_done = 0;   // serial of the last request prepared or failed
  std::string error;             // why the last request failed, or empty
  double last_seconds = 0.0;     // wall time of the last prepareParams [s]
};

class ParamTuner {
 public:
  explicit ParamTuner(std::function<void(PreparedChange)> deliver);
  /// Stops the thread; a request still waiting is dropped.
  ~ParamTuner();
  ParamTuner(const ParamTuner&) = delete;
  ParamTuner& operator=(const ParamTuner&) = delete;

  /// Prepares `params` (complete) for the controller of `loop` (kept alive meanwhile).
  void request(std::shared_ptr<const SimLoop> loop, std::uint64_t generation,
               std::uint64_t serial, control::ParamValues params);
  TunerStatus status() const;

 private:
  struct Request {
    std::shared_ptr<const SimLoop> loop;
    std::uint64_t generation = 0;
    std::uint64_t serial = 0;
    control::ParamValues params;
  };
  void run();

  std::function<void(PreparedChange)> deliver_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::optional<Request> pending_;
  bool stop_ = false;
  TunerStatus status_;
  std::thread thread_;
};

}  // namespace pushsim::app
