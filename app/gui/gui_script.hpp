#pragma once
// Scripted input for pushsim-gui (--script FILE): what a person would do, at given
// simulated times, for smoke tests and for reproducible screenshots. One command a line:
//
//   # comment
//   <t [s]> <command> [arguments]
//
// A command runs once the simulated time reaches t and every earlier command has run.
// Mouse and key commands go through the same input handling as the real mouse and keyboard.
//   key NAME                     press and release a key (W, A, S, D, SPACE, PERIOD, R, ...)
//   click X Y                    left click at window pixel (x right, y down)
//   drag X0 Y0 X1 Y1 [FRAMES] [BUTTON] [shift]
//                                press at (X0, Y0), move to (X1, Y1) over FRAMES frames
//                                (default 10), release; BUTTON left (default), right or middle
//   scroll X Y STEPS             mouse wheel at (X, Y)
//   move X Y                     moves the mouse (no button)
//   play | pause | reset         as the buttons (a pause stops the physics at exactly its time)
//   step N                       N single steps
//   speed F                      simulated seconds per wall second (0: as fast as possible)
//   param KEY VALUE              sets every entry of a controller or actuation parameter (as
//                                the tuning panels do; a choice by its index)
//   overlay NAME on|off          robot wall candidates push_arrows contact_arrows com zmp
//                                support_polygon plan text
//   camera PRESET                side front follow free
//   joint NAME                   the joint whose torque is plotted
//   gait FIELD VALUE             edits a field in the gait panel (walking_lqr): pattern,
//                                steps, single_support, double_support, step_length,
//                                step_width (a number or auto), turn
//   walk start|stop|apply        the gait panel's buttons: start walking the edited gait,
//                                stop, or apply the edited gait to the walk in progress
//   open FILE                    opens another scenario
//   save-session FILE | save-params FILE
//   screenshot FILE              writes the window (panels included) as PNG
//   wait-frames N                lets N frames pass
//   wait-idle                    waits until parameter changes and commands have applied
//   quit                         closes the window
// Once a script has used the mouse, the mouse stays where the script left it (the real
// cursor, e.g. Xvfb's, no longer moves it).
#include <string>
#include <vector>

namespace pushsim::app {

struct ScriptCommand {
  double t = 0.0;                 // simulated time it waits for [s]
  std::string name;
  std::vector<std::string> args;
  int line = 0;                   // in the file, for messages
};

/// Parses a script. @throws std::invalid_argument naming file:line on an unknown command,
/// a wrong argument count, a bad number, or times that go backwards.
std::vector<ScriptCommand> parseGuiScript(const std::string& text, const std::string& file);

/// Reads and parses a script file. @throws std::runtime_error if it cannot be read, and as
/// parseGuiScript().
std::vector<ScriptCommand> loadGuiScript(const std::string& path);

/// The number argument `i` of `c`. @throws std::invalid_argument naming the line.
double scriptNumber(const ScriptCommand& c, std::size_t i, const std::string& file);

}  // namespace pushsim::app
