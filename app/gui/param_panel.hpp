#pragma once
// Tuning widgets generated from ParamSpecs, the same definitions the scenario loader parses:
// one drag field per scalar, and per-joint or vector parameters as a field that sets every
// entry plus a tree with one field per entry. Nothing here is written per parameter.
#include <string>
#include <vector>

#include "control/controller/param_spec.hpp"
#include "control/model/model.hpp"

namespace pushsim::app {

/// Draws the widgets of `specs` editing `values` (complete). Parameters that are not live
/// are shown disabled; parameters with choices are combo boxes. @returns whether any value
/// changed this frame.
bool paramPanel(const char* id, const std::vector<control::ParamSpec>& specs,
                control::ParamValues& values, const control::Model& model);

/// The drag speed of a field showing `value` within [min, max]: about 1 % of the value's
/// magnitude, or of the range for values near 0.
float dragSpeed(double value, double min, double max);

/// Sets every entry of parameter `key` to `value` (a script's `param KEY VALUE`).
/// @throws std::invalid_argument, changing nothing, if no spec has that key, or the value is not
///   finite, outside the spec's bounds (the message gives them) or not whole for an integer spec.
void setParamEverywhere(const std::vector<control::ParamSpec>& specs, control::ParamValues& values,
                        const std::string& key, double value);


}  // namespace pushsim::app
