#pragma once
// Recorded push profiles: CSV with a header row `t,fx,fy,fz` and optionally `px,py,pz`
// (any column order). t is time since the push start [s], f the world force [N], p the
// application point in the pushed link's frame [m].
#include <string>

#include "engine/world/push.hpp"

namespace pushsim::engine {

/// @throws ScenarioError naming file:line and the column on any bad cell.
RecordedProfile loadPushCsv(const std::string& path);

}  // namespace pushsim::engine
