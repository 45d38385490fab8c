#pragma once
// Binds a SimLoop's per-tick data to the columns of log.csv (documented in README.md).
#include <Eigen/Core>
#include <string>
#include <vector>

#include "app/runner/sim_loop.hpp"

namespace pushsim::app {

/// Column names of log.csv for this loop's model and controller telemetry.
std::vector<std::string> logColumns(const SimLoop& loop);

/// Fills `row` (sized logColumns().size()) with the current tick. No allocation.
void fillLogRow(const SimLoop& loop, Eigen::VectorXd& row);

}  // namespace pushsim::app
