#pragma once
// summary.json of a run (documented in README.md).
#include <string>

#include "app/runner/headless_run.hpp"

namespace pushsim::app {

std::string summaryJson(const SimLoop& loop, const RunResult& result);

}  // namespace pushsim::app
