#pragma once
// `pushsim gains SCENARIO --out DIR`: the LQR gain matrix of a scenario's controller, as a
// CSV and as heatmaps in the style of thesis Fig. 4.2 (rows joint torques, columns states,
// both grouped by left leg, right leg, torso, arms and, for columns, the base), with the
// Frobenius norms of K and of the PD-diag gains (thesis sec. 4.2: ~650 vs ~1500).
#include <CLI/CLI.hpp>

namespace pushsim::app {

/// Adds `gains SCENARIO --out DIR [--controller lqr|lqr_momentum|pd_diag] [--compare-pd
/// SCENARIO]`. It writes DIR/K.csv, DIR/K_position.png and DIR/K_velocity.png.
void registerGainsCommand(CLI::App& app);

}  // namespace pushsim::app
