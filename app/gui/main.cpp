// pushsim-gui SCENARIO: the interactive app (README.md, docs/gui.md).
#include <CLI/CLI.hpp>

#include <exception>
#include <iostream>

#include "app/gui/gui_app.hpp"

int main(int argc, char** argv) {
  pushsim::app::GuiOptions o;
  CLI::App cli("pushsim-gui: push the humanoid with the mouse, tune its controller live, record "
               "and replay sessions");
  cli.add_option("scenario", o.scenario, "scenario YAML file")->required()->check(CLI::ExistingFile);
  cli.add_option("--script", o.script, "scripted input: timed clicks, drags, keys, screenshots")
      ->check(CLI::ExistingFile);
  cli.add_option("--log", o.log_dir, "write the session's log.csv into this folder");
  cli.add_option("--scenarios", o.scenarios_dir, "folder listed by Open (default: the repo's scenarios/)");
  cli.add_option("--stats", o.stats, "write frame and physics timings as JSON at exit");
  cli.add_option("--width", o.width, "window width [px] (default: 1280, less to fit the screen)")
      ->check(CLI::Range(320, 7680));
  cli.add_option("--height", o.height, "window height [px] (default: 720, less to fit the screen)")
      ->check(CLI::Range(240, 4320));
  cli.add_option("--speed", o.speed, "simulated seconds per wall second, 0 for as fast as possible")
      ->check(CLI::Range(0.0, 100.0))->capture_default_str();
  cli.add_flag("--paused", o.paused, "start paused");
  cli.add_option("--max-fps", o.max_fps, "frame rate cap, 0 for none")->check(CLI::Range(0.0, 1000.0))
      ->capture_default_str();
  cli.add_option("--render-scale", o.render_scale, "render the 3D view at this fraction of the window")
      ->check(CLI::Range(0.1, 1.0))->capture_default_str();
  cli.add_flag("--vsync", o.vsync, "wait for the display's refresh");
  cli.add_flag("!--no-finish", o.finish_frames, "let frames pipeline into the swap (no glFinish)");
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return cli.exit(e) == 0 ? 0 : 2;
  }
  try {
    return pushsim::app::runGui(o);
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
}
