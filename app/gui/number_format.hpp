#pragma once
// Numbers as the panels show them: a few significant digits with the trailing zeros dropped
// ("0.45 m", not "0.450000 m"), and a word instead of "nan" where a value does not exist (the
// ZMP without ground contact). Plain functions, no ImGui, so that they are tested headless.
#include <string>
#include <string_view>

namespace pushsim::app {

/// x with `digits` (1..9) significant digits, trailing zeros dropped: 0.45 -> "0.45",
/// 2.0 -> "2", -0.00012345 -> "-0.000123", 1234.4 -> "1234" (from 1e-4 to 1e6 in fixed
/// point, the integer part never cut), 1.5e-7 -> "1.5e-07"; "-0" prints as "0"; NaN and
/// infinite values give "nan" / "inf" / "-inf".
std::string formatNumber(double x, int digits = 3);

/// formatNumber(x) followed by " unit" (no space for an empty unit); `missing` when x is NaN
/// or infinite, e.g. formatQuantity(zmp_x, "m", "no contact").
std::string formatQuantity(double x, std::string_view unit, std::string_view missing = "--",
                           int digits = 3);

}  // namespace pushsim::app
