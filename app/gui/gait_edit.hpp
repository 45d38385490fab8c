#pragma once
// Editing a gait as the GUI's gait panel and its script do (docs/gui.md): one field at a time,
// by its scenario key, leaving out what the pattern does not take, so that the result reads
// like a gait section a person would write. No ImGui: tested headless.
#include <string>

#include "control/walking/gait_def.hpp"

namespace pushsim::app {

/// The pattern of `g` becomes `p` (not List: a list comes from a scenario file only); what the
/// new pattern does not take is dropped (a list's steps, a distance, step_width in place, lift
/// false but in place) and the first foot goes back to auto. @throws std::invalid_argument for
/// List.
void setGaitPattern(control::GaitDef& g, control::GaitPattern p);

/// Sets field `field` of `g` from text: pattern (a name), steps (an integer; replaces a
/// distance), single_support, double_support [s], step_length, turn [m, rad], step_width [m]
/// or "auto" (the width the feet stand at). The def is not validated: see gaitDefProblems.
/// @throws std::invalid_argument naming the field for an unknown field or a value that does
///   not parse.
void setGaitField(control::GaitDef& g, const std::string& field, const std::string& value);

}  // namespace pushsim::app
