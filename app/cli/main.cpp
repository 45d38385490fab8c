// pushsim: the headless command line. Exit codes: 0 the command completed (a fall is a
// result, not an error), 2 bad input, 1 internal failure.
#include <CLI/CLI.hpp>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command_list.hpp"
#include "control/model/urdf_parser.hpp"
#include "engine/scenario/scenario_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pushsim " PUSHSIM_VERSION ": humanoid push-recovery simulator"};
  app.require_subcommand(1);
  app.set_version_flag("--version", PUSHSIM_VERSION);
  pushsim::app::registerCommands(app);
  // `--dir -x` (maxpush): CLI11 takes a value that starts with '-' for an option, so the
  // negative directions are glued to their option before parsing
  std::vector<std::string> args(argv, argv + argc);
  for (std::size_t i = 1; i + 1 < args.size(); ++i) {
    if (args[i] == "--dir" && (args[i + 1] == "-x" || args[i + 1] == "-y")) {
      args[i] += "=" + args[i + 1];
      args.erase(args.begin() + static_cast<std::ptrdiff_t>(i) + 1);
    }
  }
  std::vector<char*> argv2;
  for (std::string& a : args) argv2.push_back(a.data());
  try {
    app.parse(static_cast<int>(argv2.size()), argv2.data());
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::RuntimeError& e) {
    return e.get_exit_code();
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  } catch (const pushsim::engine::ScenarioError& e) {
    std::cerr << "pushsim: " << e.what() << "\n";
    return 2;
  } catch (const pushsim::control::UrdfError& e) {
    std::cerr << "pushsim: " << e.what() << "\n";
    return 2;
  } catch (const std::invalid_argument& e) {
    std::cerr << "pushsim: invalid input: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "pushsim: internal failure: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
