#include "app/gui/gait_edit.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace pushsim::app {
namespace {

using control::GaitPattern;

bool takesDistance(GaitPattern p) {
  return p == GaitPattern::Forward || p == GaitPattern::Backward || p == GaitPattern::SidewaysLeft ||
         p == GaitPattern::SidewaysRight;
}

double number(const std::string& field, const std::string& text) {
  double x = 0.0;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
  if (ec != std::errc() || end != text.data() + text.size() || !std::isfinite(x)) {
    throw std::invalid_argument("gait " + field + ": expected a number, got '" + text + "'");
  }
  return x;
}

}  // namespace

void setGaitPattern(control::GaitDef& g, GaitPattern p) {
  if (p == GaitPattern::List) {
    throw std::invalid_argument("gait pattern: a list of steps comes from a scenario file only");
  }
  if (p == g.pattern) return;
  g.pattern = p;
  g.list.clear();
  if (p == GaitPattern::InPlace) g.step_width.reset();
  if (!takesDistance(p)) g.distance.reset();
  if (p != GaitPattern::InPlace) g.lift = true;  // weight shifts without steps: in place only
  g.first_foot = control::FirstFoot::Auto;
}

void setGaitField(control::GaitDef& g, const std::string& field, const std::string& value) {
  if (field == "pattern") {
    const std::optional<GaitPattern> p = control::parseGaitPattern(value);
    if (!p) throw std::invalid_argument("gait pattern: unknown pattern '" + value + "'");
    setGaitPattern(g, *p);
  } else if (field == "steps") {
    const double n = number(field, value);
    if (n != std::floor(n) || std::abs(n) > 1e6) {
      throw std::invalid_argument("gait steps: expected a whole number, got '" + value + "'");
    }
    g.steps = static_cast<int>(n);
    g.distance.reset();
  } else if (field == "single_support") {
    g.single_support = number(field, value);
  } else if (field == "double_support") {
    g.double_support = number(field, value);
  } else if (field == "step_length") {
    g.step_length = number(field, value);
  } else if (field == "turn") {
    g.turn = number(field, value);
  } else if (field == "step_width") {
    if (value == "auto") g.step_width.reset();
    else g.step_width = number(field, value);
  } else {
    throw std::invalid_argument("gait: no field '" + field +
                                "' (pattern, steps, single_support, double_support, step_length, "
                                "step_width, turn)");
  }
}

}  // namespace pushsim::app
