#pragma once
// McCormick envelope of a bilinear term W = S f over a box (G. McCormick, 1976; the
// relaxation used by thesis eq. 5.18). From the four products of non-negative factors
//   (S - S_lo)(f - f_lo) >= 0,  (S_hi - S)(f_hi - f) >= 0,
//   (S_hi - S)(f - f_lo) >= 0,  (S - S_lo)(f_hi - f) >= 0
// follow, for every (S, f) in the box,
//   W >= S_lo f + S f_lo - S_lo f_lo      W >= S_hi f + S f_hi - S_hi f_hi
//   W <= S_hi f + S f_lo - S_hi f_lo      W <= S_lo f + S f_hi - S_lo f_hi
// The envelope is exact (lo = hi = S f) on the edges of the box and loosest at its centre,
// where its width is (S_hi - S_lo)(f_hi - f_lo) / 2.
namespace pushsim::control {

struct McCormickBox {
  double s_lo = 0.0, s_hi = 0.0;  // range of S
  double f_lo = 0.0, f_hi = 0.0;  // range of f
};

struct WRange {
  double lo = 0.0;
  double hi = 0.0;
};

/// The values of W the envelope allows at (s, f).
inline WRange mcCormickRange(const McCormickBox& b, double s, double f) {
  const double lo1 = b.s_lo * f + s * b.f_lo - b.s_lo * b.f_lo;
  const double lo2 = b.s_hi * f + s * b.f_hi - b.s_hi * b.f_hi;
  const double hi1 = b.s_hi * f + s * b.f_lo - b.s_hi * b.f_lo;
  const double hi2 = b.s_lo * f + s * b.f_hi - b.s_lo * b.f_hi;
  return WRange{lo1 > lo2 ? lo1 : lo2, hi1 < hi2 ? hi1 : hi2};
}

}  // namespace pushsim::control
