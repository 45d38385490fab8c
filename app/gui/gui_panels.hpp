#pragma once
// The ImGui windows of pushsim-gui: simulation controls, pushing, view and overlays, the
// generated tuning panel, live plots and the gain heatmap. They read GuiState (and its
// snapshot) and act through GuiActions; none of them touches the simulation directly.
#include <string>

#include "app/gui/gui_state.hpp"
#include "app/gui/param_tuner.hpp"
#include "engine/render/camera.hpp"

namespace pushsim::app {

class GuiActions {
 public:
  virtual ~GuiActions() = default;
  virtual void setRunning(bool running) = 0;
  virtual void step(int ticks) = 0;
  virtual void reset() = 0;
  virtual void open(const std::string& path) = 0;
  virtual void setSpeed(double speed) = 0;
  virtual void saveSession(const std::string& path) = 0;
  virtual void saveParams(const std::string& path) = 0;
  /// GuiState::edit_params changed: prepare and apply them.
  virtual void paramsEdited() = 0;
  /// GuiState::edit_actuation changed: apply it.
  virtual void actuationEdited() = 0;
  virtual void cameraPreset(engine::CameraPreset preset) = 0;
  /// GuiState::overlays, torque_joint or plot_window changed.
  virtual void viewChanged() = 0;
  virtual TunerStatus tuner() const = 0;
};

/// The speeds offered, in simulated seconds per wall second (0: as fast as possible).
const std::vector<double>& speedChoices();

/// Draws every window for this frame; `width` x `height` is the window size [px].
void drawPanels(GuiState& state, GuiActions& actions, int width, int height);

/// The plot channels (PlotHistory indices, plot_signals.hpp) the plots window draws.
std::vector<int> plotChannelSelection(const control::Model& model, int torque_joint);

}  // namespace pushsim::app
