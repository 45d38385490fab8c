#pragma once
// Overlaps the CPU end of a frame with the GL work of the next one.
//
// After glReadPixels a frame still needs its conversion (flip, RGBA -> RGB, edge filter:
// 2-3 ms at 720p) and its sinks (PNG encoding, the ffmpeg pipe). On llvmpipe the GL worker
// threads sit idle while the main thread builds and submits the next frame, so a worker thread
// that converts and delivers frame k while frame k+1 is drawn uses that idle core. One frame is
// in flight at a time, so frames are delivered in order and the memory is two raw frames.
//
//   FramePipeline pipeline(deliver);         // deliver(image, copies) runs on the worker
//   for each frame: renderer.render(...); renderer.readRaw(raw); pipeline.push(raw, copies);
//   pipeline.finish();                       // waits for the last frame
//
// An exception thrown by `deliver` (a sink that cannot write) is kept and rethrown on the
// caller's thread by the next push() or finish(); frames pushed after it are dropped.
#include <condition_variable>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

#include "engine/render/edge_aa.hpp"
#include "engine/render/image.hpp"

namespace pushsim::engine {

class FramePipeline {
 public:
  /// Receives each converted frame and how many times it is due (a video repeats a frame
  /// when the physics runs slower than the frame rate).
  using Deliver = std::function<void(const ImageRgb8& image, int copies)>;

  /// Starts the worker. `resolve_threads` bands of the conversion run in parallel on it.
  explicit FramePipeline(Deliver deliver, int resolve_threads = 1);
  /// Waits for the frame in flight; an error it raised is dropped (call finish() to see it).
  ~FramePipeline();
  FramePipeline(const FramePipeline&) = delete;
  FramePipeline& operator=(const FramePipeline&) = delete;

  /// Hands `raw` to the worker, after the previous frame is done with. `raw` comes back
  /// holding that previous frame's buffers, ready to be filled again (no allocation once both
  /// are sized). @throws what an earlier delivery threw.
  void push(RawFrame& raw, int copies = 1);
  /// Waits until every pushed frame is delivered. @throws what a delivery threw.
  void finish();
  /// Frames delivered so far.
  long delivered() const;

 private:
  void run();
  void waitIdle(std::unique_lock<std::mutex>& lock);
  void rethrow(std::unique_lock<std::mutex>& lock);

  Deliver deliver_;
  int resolve_threads_;
  RawFrame job_;
  int copies_ = 1;
  ImageRgb8 image_;
  std::vector<std::uint8_t> luma_;
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  bool busy_ = false;
  bool stop_ = false;
  long delivered_ = 0;
  std::exception_ptr error_;
  std::thread worker_;  // last: starts after everything it uses exists
};

}  // namespace pushsim::engine
