#pragma once
// The size and place of pushsim-gui's window on the monitor: a window taller than the
// screen's work area (the screen less the task bars) has its bottom, and the panels' lower
// half, out of reach. Plain arithmetic, no GLFW, so that it is tested headless; gui_app.cpp
// asks GLFW for the work area (glfwGetMonitorWorkarea) and applies the result.
#include <optional>

namespace pushsim::app {

/// A rectangle on the virtual desktop [px].
struct ScreenRect {
  int x = 0;
  int y = 0;
  int width = 0;
  int height = 0;
};

struct WindowFitDef {
  int default_width = 1280;  // the size asked for when none is given [px] (the speed table of
  int default_height = 720;  // docs/gui.md was measured at it)
  int margin = 24;           // kept free around a window of the default size, each side [px]
  int decoration = 32;       // what a window manager adds above the client area (title bar) [px]
  int min_width = 320;       // never smaller (the panels need some room) [px]
  int min_height = 240;
};

/// The client area of the window [px]. `width` / `height` 0 ask for the default size, which
/// shrinks to fit the work area less the margins and the decoration; a size given explicitly
/// is kept unless it is larger than the work area, which it is shrunk to. Never below the
/// minimum size. Without a work area (no monitor reported) the requested or default size is
/// kept. The window is centred in the work area with room for its title bar when there is.
ScreenRect fitWindow(int width, int height, const std::optional<ScreenRect>& work_area,
                     const WindowFitDef& def = WindowFitDef{});

}  // namespace pushsim::app
