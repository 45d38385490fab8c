#include "app/runner/output_budget.hpp"

#include <cmath>
#include <cstdio>
#include <stdexcept>
#include <system_error>

namespace pushsim::app {
namespace {

std::string bytes(double b) {
  char text[32];
  if (b >= 1e9) std::snprintf(text, sizeof(text), "%.1f GB", b / 1e9);
  else if (b >= 1e6) std::snprintf(text, sizeof(text), "%.1f MB", b / 1e6);
  else std::snprintf(text, sizeof(text), "%.0f kB", b / 1e3);
  return text;
}

std::string general(double x) {
  char text[32];
  std::snprintf(text, sizeof(text), "%.3g", x);
  return text;
}

constexpr const char* kOverride = "; pass --allow-large to run it anyway";

}  // namespace

OutputEstimate estimateOutputs(const engine::Scenario& s, long log_columns,
                               const std::optional<VideoPlan>& video) {
  OutputEstimate e;
  // the loop ticks until duration - dt / 2 and writes a row every log_every ticks
  const double ticks = std::floor(s.duration / s.world.dt + 0.5);
  if (s.output.log) {
    e.log_rows = static_cast<long>(std::floor(ticks / s.output.log_every));
    e.log_columns = log_columns;
    e.log_bytes = static_cast<double>(e.log_rows) * static_cast<double>(log_columns) * kLogBytesPerValue;
  }
  if (video) {
    // the frame of time 0 and one every 1 / fps after it
    e.video_frames = static_cast<long>(std::floor(s.duration * video->fps)) + 1;
    e.video_pixels = static_cast<double>(e.video_frames) * video->width * video->height;
    if (video->png_frames) e.frame_bytes = e.video_pixels * kPngBytesPerPixel;
  }
  return e;
}

void checkOutputBudget(const engine::Scenario& s, const OutputEstimate& e,
                       const std::filesystem::path& out_dir, const std::filesystem::path& frames_dir,
                       bool allow_large, const OutputLimits& limits) {
  if (allow_large) return;
  const std::string where = s.path.empty() ? std::string("the scenario") : s.path;
  if (e.log_bytes > limits.log_bytes) {
    throw std::invalid_argument(
        where + ": duration " + general(s.duration) + " s at world.dt " + general(s.world.dt) +
        " s and output.log_every " + std::to_string(s.output.log_every) + ": " +
        std::to_string(e.log_rows) + " log rows of " + std::to_string(e.log_columns) +
        " columns, about " + bytes(e.log_bytes) + " of log.csv, more than the " + bytes(limits.log_bytes) +
        " allowed; raise output.log_every, shorten duration or set output.log: false" + kOverride);
  }
  if (e.video_pixels > limits.video_pixels) {
    throw std::invalid_argument(
        "--fps, --width, --height: " + general(s.duration) + " s of video is " +
        std::to_string(e.video_frames) + " frames, " + general(e.video_pixels) + " pixels to render, more than the " +
        general(limits.video_pixels) + " allowed (about 18 min of rendering on 2 cores); lower them or shorten " +
        where + "'s duration" + kOverride);
  }
  // the MP4 is small beside the log and the frames: not counted
  const auto fits = [](const std::filesystem::path& dir, double need, const std::string& option,
                       const std::string& what) {
    std::error_code ec;
    const std::filesystem::space_info space = std::filesystem::space(dir, ec);
    if (ec || need <= static_cast<double>(space.available)) return;
    throw std::invalid_argument(option + ": '" + dir.string() + "': " + what + " would take about " + bytes(need) +
                                ", and its file system has " + bytes(static_cast<double>(space.available)) +
                                " free" + kOverride);
  };
  if (e.log_bytes > 0.0) fits(out_dir, e.log_bytes, "--out", "log.csv");
  if (e.frame_bytes > 0.0 && !frames_dir.empty()) fits(frames_dir, e.frame_bytes, "--frames", "the PNG frames");
}

}  // namespace pushsim::app
