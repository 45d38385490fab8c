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
  /// A walking controller: walk on with `gait` from now (or start walking), or stop.
  virtual void setGait(const control::GaitDef& gait) = 0;
  virtual void stopWalking() = 0;
  virtual TunerStatus tuner() const = 0;
};

/// The speeds offered, in simulated seconds per wall second (0: as fast as possible).
const std::vector<double>& speedChoices();

/// Draws every window for this frame; `width` x `height` is the window size [px].
void drawPanels(GuiState& state, GuiActions& actions, int width, int height);

/// What Esc did.
enum class EscapeAction { None, ClosedPopups, CancelledAim };

/// Esc was pressed this frame (call after ImGui::NewFrame, before drawPanels): it closes the
/// open popups (combo boxes) if there are any, and only when there are none cancels a push
/// being aimed. While ImGui has the keyboard (`keyboard_captured`: a text field is being
/// edited) Esc is ImGui's alone.
EscapeAction onEscape(GuiState& state, bool keyboard_captured);

/// The plot channels (PlotHistory indices, plot_signals.hpp) the plots window draws, of the
/// history's `channels`: CoM, ZMP, forces, push, the torques of `torque_joint`, and the CoM
/// and ZMP references when the history has them (a walking controller's telemetry).
std::vector<int> plotChannelSelection(const std::vector<std::string>& channels,
                                      const control::Model& model, int torque_joint);

}  // namespace pushsim::app
