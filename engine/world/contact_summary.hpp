#pragma once
// Derived contact quantities (per-foot CoP, measured ZMP) from the raw contact points.
#include "engine/world/contact_report.hpp"

namespace pushsim::engine {

/// Fills the per-foot, ZMP and flag fields of `report` from report.points.
/// The ZMP is the point on the ground where the ground reaction forces have no horizontal
/// moment: the normal-force-weighted mean of ground contact points on flat ground z = 0.
void summarizeContacts(ContactReport& report, int left_foot_body, int right_foot_body);

}  // namespace pushsim::engine
