#pragma once
// What a run will write and render, estimated before it starts: a scenario of hours at a
// 1 kHz log, or a video of hours at 4K, would fill the disk or run for half a day before the
// user learns it. Such runs are refused up front with the estimate and the key that set it,
// unless they are asked for explicitly (`pushsim run --allow-large`).
#include <filesystem>
#include <optional>
#include <string>

#include "engine/scenario/scenario_def.hpp"

namespace pushsim::app {

/// The limits beyond which a run needs --allow-large.
struct OutputLimits {
  double log_bytes = 4e9;        // estimated log.csv size [bytes]
  double video_pixels = 1e11;    // frames x width x height: about 18 min of rendering at the
                                 // ~90 Mpixel/s of docs/rendering.md (2 cores, llvmpipe)
};

struct VideoPlan {
  double fps = 30.0;  // [1/s]
  int width = 1280;   // [px]
  int height = 720;   // [px]
  bool png_frames = false;  // a PNG per frame besides (or instead of) the MP4
};

struct OutputEstimate {
  long log_rows = 0;
  long log_columns = 0;
  double log_bytes = 0.0;     // [bytes]
  long video_frames = 0;
  double video_pixels = 0.0;  // frames x width x height
  double frame_bytes = 0.0;   // the PNG frames' estimated size [bytes]
};

/// Measured on the shipped scenarios' logs: 16.4 characters a value with its comma.
constexpr double kLogBytesPerValue = 17.0;
/// A rendered PNG frame of the scene: 0.34-0.35 bytes a pixel, measured at 1280 x 720.
constexpr double kPngBytesPerPixel = 0.35;

/// `log_columns`: logColumns(loop).size(). `video`: none when no video or frames are made.
OutputEstimate estimateOutputs(const engine::Scenario& scenario, long log_columns,
                               const std::optional<VideoPlan>& video);

/// @throws std::invalid_argument naming the scenario's keys (duration, world.dt,
///   output.log_every) or the options (--fps, --width, --height) and the estimate, when the
///   estimate is beyond `limits`, or when the log would not fit in the free space of
///   `out_dir`'s file system or the PNG frames in `frames_dir`'s (empty: none). The folders
///   exist (engine::prepareOutputFolder). `allow_large` skips every check.
void checkOutputBudget(const engine::Scenario& scenario, const OutputEstimate& estimate,
                       const std::filesystem::path& out_dir, const std::filesystem::path& frames_dir,
                       bool allow_large,
                       const OutputLimits& limits = {});

}  // namespace pushsim::app
