#include "app/cli/command_list.hpp"

#include "app/cli/run_command.hpp"

namespace pushsim::app {

void registerCommands(CLI::App& app) { registerRunCommand(app); }

}  // namespace pushsim::app
