#include "app/gui/number_format.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pushsim::app {
namespace {

// drops the zeros after the decimal point, and the point itself if nothing is left
void trimZeros(std::string& s) {
  const std::size_t dot = s.find('.');
  if (dot == std::string::npos) return;
  const std::size_t exp = s.find_first_of("eE", dot);
  std::string tail = exp == std::string::npos ? "" : s.substr(exp);
  std::string head = s.substr(0, exp == std::string::npos ? s.size() : exp);
  while (!head.empty() && head.back() == '0') head.pop_back();
  if (!head.empty() && head.back() == '.') head.pop_back();
  s = head + tail;
}

}  // namespace

std::string formatNumber(double x, int digits) {
  digits = std::clamp(digits, 1, 9);
  if (std::isnan(x)) return "nan";
  if (std::isinf(x)) return x > 0.0 ? "inf" : "-inf";
  char buf[64];
  const double a = std::abs(x);
  if (a == 0.0) return "0";
  if (a >= 1e-4 && a < 1e6) {
    // fixed point with `digits` significant digits, but never fewer than the integer part
    const int magnitude = static_cast<int>(std::floor(std::log10(a)));  // -4..5
    const int decimals = std::max(0, digits - 1 - magnitude);
    std::snprintf(buf, sizeof(buf), "%.*f", decimals, x);
  } else {
    std::snprintf(buf, sizeof(buf), "%.*e", digits - 1, x);
  }
  std::string s = buf;
  trimZeros(s);
  if (s == "-0") s = "0";
  return s;
}

std::string formatQuantity(double x, std::string_view unit, std::string_view missing, int digits) {
  if (!std::isfinite(x)) return std::string(missing);
  std::string s = formatNumber(x, digits);
  if (!unit.empty()) {
    s += ' ';
    s += unit;
  }
  return s;
}

}  // namespace pushsim::app
