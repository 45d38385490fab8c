#include "control/walking/cart_table.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pushsim::control {
namespace {

void requirePositive(double value, const char* name) {
  if (!(std::isfinite(value) && value > 0.0)) {
    throw std::invalid_argument(std::string("makeCartTable: ") + name +
                                " must be finite and > 0, got " + std::to_string(value));
  }
}

}  // namespace

CartTable makeCartTable(double com_height, double period, double gravity) {
  requirePositive(com_height, "com_height");
  requirePositive(period, "period");
  requirePositive(gravity, "gravity");
  CartTable m;
  m.com_height = com_height;
  m.period = period;
  m.gravity = gravity;
  const double T = period;
  // the cubic c(t) under constant jerk, sampled at t = T
  m.A << 1.0, T, T * T / 2.0,
         0.0, 1.0, T,
         0.0, 0.0, 1.0;
  m.B << T * T * T / 6.0, T * T / 2.0, T;
  m.C << 1.0, 0.0, -com_height / gravity;
  return m;
}

}  // namespace pushsim::control
