#include "engine/render/edge_aa.hpp"

#include <algorithm>
#include <cstdlib>

namespace pushsim::engine {
namespace {

// contrast below max(kMinContrast, brightest / 8) is not an edge (flat or textured area)
constexpr int kMinContrast = 20;
// how far the walk along an edge looks for its end [px]
constexpr int kMaxSteps = 10;

struct Frame {
  const std::uint8_t* rgba;  // bottom-up source
  const std::uint8_t* luma;  // top-down
  int w;
  int h;
  int L(int x, int y) const { return luma[static_cast<std::size_t>(y) * w + x]; }
  const std::uint8_t* src(int x, int y) const {
    return rgba + (static_cast<std::size_t>(h - 1 - y) * w + x) * 4;
  }
};

// distance [px] from (x, y) along `step` to where the edge between (x, y) and its pair
// pixel (offset `across`) ends, and the luma change found there
void walk(const Frame& f, int x, int y, int sx, int sy, int ax, int ay, int edge_luma2,
          int gradient2, int& distance, int& delta2) {
  for (int k = 1; k <= kMaxSteps; ++k) {
    const int px = x + k * sx;
    const int py = y + k * sy;
    if (px < 0 || py < 0 || px >= f.w || py >= f.h || px + ax < 0 || py + ay < 0 ||
        px + ax >= f.w || py + ay >= f.h) {
      distance = k;
      delta2 = 0;
      return;
    }
    // doubled lumas avoid halving: avg2 = L(p) + L(pair of p)
    const int d = f.L(px, py) + f.L(px + ax, py + ay) - edge_luma2;
    if (4 * std::abs(d) >= gradient2) {
      distance = k;
      delta2 = d;
      return;
    }
  }
  distance = kMaxSteps + 1;
  delta2 = 0;
}

void filterPixel(const Frame& f, int x, int y, std::uint8_t* out) {
  const int c = f.L(x, y);
  const int n = f.L(x, y - 1);
  const int s = f.L(x, y + 1);
  const int w = f.L(x - 1, y);
  const int e = f.L(x + 1, y);
  const int hi = std::max({c, n, s, w, e});
  const int lo = std::min({c, n, s, w, e});
  const int range = hi - lo;
  if (range < std::max(kMinContrast, hi >> 3)) return;

  const int nw = f.L(x - 1, y - 1);
  const int ne = f.L(x + 1, y - 1);
  const int sw = f.L(x - 1, y + 1);
  const int se = f.L(x + 1, y + 1);
  // second differences across rows and across columns tell the edge's orientation
  const int across_rows = 2 * std::abs(n + s - 2 * c) + std::abs(nw + sw - 2 * w) +
                          std::abs(ne + se - 2 * e);
  const int across_columns = 2 * std::abs(w + e - 2 * c) + std::abs(nw + ne - 2 * n) +
                             std::abs(sw + se - 2 * s);
  const bool horizontal = across_rows >= across_columns;

  // the neighbour on the other side of the edge
  int ax = 0;
  int ay = 0;
  int pair = 0;
  if (horizontal) {
    const bool up = std::abs(n - c) >= std::abs(s - c);
    ay = up ? -1 : 1;
    pair = up ? n : s;
  } else {
    const bool left = std::abs(w - c) >= std::abs(e - c);
    ax = left ? -1 : 1;
    pair = left ? w : e;
  }
  const int gradient2 = 2 * std::abs(pair - c);
  const int edge_luma2 = c + pair;

  // walk along the edge both ways to its ends
  const int sx = horizontal ? 1 : 0;
  const int sy = horizontal ? 0 : 1;
  int d_neg = 0;
  int d_pos = 0;
  int delta_neg = 0;
  int delta_pos = 0;
  walk(f, x, y, -sx, -sy, ax, ay, edge_luma2, gradient2, d_neg, delta_neg);
  walk(f, x, y, sx, sy, ax, ay, edge_luma2, gradient2, d_pos, delta_pos);
  const bool nearer_neg = d_neg < d_pos;
  const int nearer = nearer_neg ? d_neg : d_pos;
  const int delta = nearer_neg ? delta_neg : delta_pos;
  // the stair step ends towards this pixel's side only if the luma there moves away from
  // this pixel's value; otherwise this pixel is on the flat part of the step
  const bool c_above = 2 * c > edge_luma2;
  const bool step_here = delta != 0 && ((delta < 0) == c_above);
  const float span = static_cast<float>(d_neg + d_pos - 1);
  float weight = step_here ? std::max(0.0f, 0.5f - (static_cast<float>(nearer) - 0.5f) / span) : 0.0f;

  // pixels that stand out from their whole neighbourhood (thin features, corners) get a
  // little of it; a pixel beside a straight edge scores 1/3 here and is left alone
  const int average12 = 2 * (n + s + w + e) + nw + ne + sw + se;
  float sub = static_cast<float>(std::abs(average12 - 12 * c)) / (12.0f * range);
  sub = std::clamp((sub - 0.4f) / 0.6f, 0.0f, 1.0f);
  sub = sub * sub * (3.0f - 2.0f * sub);
  weight = std::max(weight, 0.75f * sub * sub);
  if (weight <= 0.0f) return;

  const std::uint8_t* a = f.src(x, y);
  const std::uint8_t* b = f.src(x + ax, y + ay);
  for (int k = 0; k < 3; ++k) {
    const float v = static_cast<float>(a[k]) + (static_cast<float>(b[k]) - static_cast<float>(a[k])) * weight;
    out[k] = static_cast<std::uint8_t>(v + 0.5f);
  }
}

}  // namespace

void resolveFrame(const std::uint8_t* rgba, int width, int height, bool antialias,
                  const std::vector<PixelRect>& keep_sharp, ImageRgb8& out,
                  std::vector<std::uint8_t>& luma) {
  out.resize(width, height);
  luma.resize(static_cast<std::size_t>(width) * height);
  // flip, drop alpha and compute luma (Rec. 709 weights) in one pass
  for (int y = 0; y < height; ++y) {
    const std::uint8_t* src = rgba + static_cast<std::size_t>(height - 1 - y) * width * 4;
    std::uint8_t* dst = out.at(0, y);
    std::uint8_t* l = luma.data() + static_cast<std::size_t>(y) * width;
    for (int x = 0; x < width; ++x) {
      const unsigned r = src[0];
      const unsigned g = src[1];
      const unsigned b = src[2];
      dst[0] = static_cast<std::uint8_t>(r);
      dst[1] = static_cast<std::uint8_t>(g);
      dst[2] = static_cast<std::uint8_t>(b);
      l[x] = static_cast<std::uint8_t>((54 * r + 183 * g + 19 * b) >> 8);
      src += 4;
      dst += 3;
    }
  }
  if (!antialias || width < 3 || height < 3) return;
  const Frame frame{rgba, luma.data(), width, height};
  for (int y = 1; y < height - 1; ++y) {
    const std::uint8_t* row = luma.data() + static_cast<std::size_t>(y) * width;
    for (int x = 1; x < width - 1; ++x) {
      // most pixels are flat: all four neighbours within half the threshold means the
      // contrast is below it
      const int c = row[x];
      constexpr int kHalf = kMinContrast / 2;
      if (std::abs(row[x - 1] - c) < kHalf && std::abs(row[x + 1] - c) < kHalf &&
          std::abs(row[x - width] - c) < kHalf && std::abs(row[x + width] - c) < kHalf) {
        continue;
      }
      bool sharp = false;
      for (const PixelRect& r : keep_sharp) {
        if (x >= r.x0 && x < r.x1 && y >= r.y0 && y < r.y1) {
          sharp = true;
          break;
        }
      }
      if (!sharp) filterPixel(frame, x, y, out.at(x, y));
    }
  }
}

}  // namespace pushsim::engine
