// pushsim: the headless command line. Exit codes: 0 the command completed (a fall is a
// result, not an error), 2 bad input, 1 internal failure.
#include <CLI/CLI.hpp>
#include <iostream>

#include "app/cli/command_list.hpp"
#include "control/model/urdf_parser.hpp"
#include "engine/scenario/scenario_error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"pushsim " PUSHSIM_VERSION ": humanoid push-recovery simulator"};
  app.require_subcommand(1);
  app.set_version_flag("--version", PUSHSIM_VERSION);
  pushsim::app::registerCommands(app);
  try {
    app.parse(argc, argv);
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
