#include "engine/render/edge_aa.hpp"

#include <algorithm>
#include <bit>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace pushsim::engine {
namespace {

// contrast below max(kMinContrast, brightest / 8) is not an edge (flat or textured area)
constexpr int kMinContrast = 20;
// the offsets [px] at which the walk along an edge looks for its end: dense near the
// pixel, sparser further out, like FXAA's quality presets
constexpr int kWalk[] = {1, 2, 3, 4, 6, 8, 12};
constexpr int kWalkEnd = 16;  // assumed distance when no end was found
constexpr std::uint8_t kSolidTag = 255;

struct Frame {
  const std::uint8_t* rgba;  // bottom-up source
  const std::uint8_t* luma;  // top-down
  int w;
  int h;
  const std::uint8_t* src(int x, int y) const {
    return rgba + (static_cast<std::size_t>(h - 1 - y) * w + x) * 4;
  }
};

// distance [px] from the pixel at `p` along `step` to where the edge between it and its
// pair pixel (offset `across`) ends, and the luma change found there; `room` steps stay
// inside the frame
void walk(const std::uint8_t* p, std::ptrdiff_t step, std::ptrdiff_t across, int room, int edge_luma2,
          int gradient2, int& distance, int& delta2) {
  for (int k : kWalk) {
    if (k > room) {
      distance = k;
      delta2 = 0;
      return;
    }
    // doubled lumas avoid halving: avg2 = L(q) + L(pair of q)
    const std::ptrdiff_t o = k * step;
    const int d = p[o] + p[o + across] - edge_luma2;
    if (4 * std::abs(d) >= gradient2) {
      distance = k;
      delta2 = d;
      return;
    }
  }
  distance = kWalkEnd;
  delta2 = 0;
}

void filterPixel(const Frame& f, int x, int y, std::uint8_t* out) {
  const std::ptrdiff_t W = f.w;
  const std::uint8_t* p = f.luma + static_cast<std::size_t>(y) * f.w + x;
  const int c = p[0];
  const int n = p[-W];
  const int s = p[W];
  const int w = p[-1];
  const int e = p[1];
  const int hi = std::max({c, n, s, w, e});
  const int lo = std::min({c, n, s, w, e});
  const int range = hi - lo;
  if (range < std::max(kMinContrast, hi >> 3)) return;

  const int nw = p[-W - 1];
  const int ne = p[-W + 1];
  const int sw = p[W - 1];
  const int se = p[W + 1];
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
  const std::ptrdiff_t step = horizontal ? 1 : W;
  const std::ptrdiff_t across = ax + ay * W;
  const int room_neg = horizontal ? x : y;
  const int room_pos = horizontal ? f.w - 1 - x : f.h - 1 - y;
  int d_neg = 0;
  int d_pos = 0;
  int delta_neg = 0;
  int delta_pos = 0;
  walk(p, -step, across, room_neg, edge_luma2, gradient2, d_neg, delta_neg);
  walk(p, step, across, room_pos, edge_luma2, gradient2, d_pos, delta_pos);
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


// flip, drop alpha and compute luma (Rec. 709 weights) and tags for rows [y0, y1)
void convertRows(const std::uint8_t* rgba, int width, int height, int y0, int y1, ImageRgb8& out,
                 std::uint8_t* luma, std::uint8_t* alpha) {
  static_assert(std::endian::native == std::endian::little, "pixels are read as little-endian words");
  const auto w = static_cast<std::size_t>(width);
  if (w == 0) return;
  for (int y = y0; y < y1; ++y) {
    const std::uint8_t* src = rgba + static_cast<std::size_t>(height - 1 - y) * w * 4;
    std::uint8_t* dst = out.at(0, y);
    std::uint8_t* l = luma + static_cast<std::size_t>(y) * w;
    std::uint8_t* a = alpha + static_cast<std::size_t>(y) * w;
    // RGB: each pixel's four bytes are stored at its three, the next pixel overwrites the
    // fourth (alpha); the last pixel of the row copies three bytes so nothing spills
    for (std::size_t x = 0; x + 1 < w; ++x) std::memcpy(dst + 3 * x, src + 4 * x, 4);
    std::memcpy(dst + 3 * (w - 1), src + 4 * (w - 1), 3);
    for (std::size_t x = 0; x < w; ++x) {
      std::uint32_t v = 0;
      std::memcpy(&v, src + 4 * x, 4);
      // little endian: r in the low byte
      const std::uint32_t r = v & 0xFFu;
      const std::uint32_t g = (v >> 8) & 0xFFu;
      const std::uint32_t b = (v >> 16) & 0xFFu;
      l[x] = static_cast<std::uint8_t>((54 * r + 183 * g + 19 * b) >> 8);
      a[x] = static_cast<std::uint8_t>(v >> 24);
    }
  }
}

// the edge filter for output rows [y0, y1); reads only the converted frame, writes only
// its own rows, so bands can run in parallel
void filterRows(const Frame& frame, const std::uint8_t* alpha, int y0, int y1,
                const std::vector<PixelRect>& keep_sharp, ImageRgb8& out, std::uint8_t* flags) {
  const auto w = static_cast<std::size_t>(frame.w);
  for (int y = std::max(y0, 1); y < std::min(y1, frame.h - 1); ++y) {
    const std::uint8_t* row = frame.luma + static_cast<std::size_t>(y) * w;
    const std::uint8_t* up = row - w;
    const std::uint8_t* down = row + w;
    const std::uint8_t* tag = alpha + static_cast<std::size_t>(y) * w;
    const std::uint8_t* tag_up = tag - w;
    const std::uint8_t* tag_down = tag + w;
    // the contrast test of filterPixel for every pixel, branch-free over bytes so the
    // compiler vectorizes it; only the few edge pixels go on to the full filter
    for (std::size_t x = 1; x + 1 < w; ++x) {
      const std::uint8_t c = row[x];
      const std::uint8_t hi = std::max(std::max(std::max(c, row[x - 1]), std::max(row[x + 1], up[x])), down[x]);
      const std::uint8_t lo = std::min(std::min(std::min(c, row[x - 1]), std::min(row[x + 1], up[x])), down[x]);
      const std::uint8_t threshold = std::max(static_cast<std::uint8_t>(kMinContrast), static_cast<std::uint8_t>(hi >> 3));
      // inside one shader-antialiased surface (same tag all around, not 255) only grid
      // lines make contrast: not a geometric edge. Bitwise, not short-circuit, logic
      // keeps the loop vectorizable.
      const std::uint8_t t = tag[x];
      const unsigned same = static_cast<unsigned>(t != kSolidTag) & static_cast<unsigned>(tag[x - 1] == t) &
                            static_cast<unsigned>(tag[x + 1] == t) & static_cast<unsigned>(tag_up[x] == t) &
                            static_cast<unsigned>(tag_down[x] == t);
      const unsigned edge = static_cast<unsigned>(static_cast<std::uint8_t>(hi - lo) >= threshold);
      flags[x] = static_cast<std::uint8_t>(edge & (same ^ 1u));
    }
    flags[0] = 0;
    flags[w - 1] = 0;
    // skip eight flat pixels at a time
    for (std::size_t x = 0; x < w; x += 8) {
      std::uint64_t word = 0;
      const std::size_t n = std::min<std::size_t>(8, w - x);
      std::memcpy(&word, flags + x, n);
      if (word == 0) continue;
      for (std::size_t k = 0; k < n; ++k) {
        if (flags[x + k] == 0) continue;
        const int px = static_cast<int>(x + k);
        bool sharp = false;
        for (const PixelRect& r : keep_sharp) {
          if (px >= r.x0 && px < r.x1 && y >= r.y0 && y < r.y1) {
            sharp = true;
            break;
          }
        }
        if (!sharp) filterPixel(frame, px, y, out.at(px, y));
      }
    }
  }
}

}  // namespace

void resolveFrame(const std::uint8_t* rgba, int width, int height, bool antialias,
                  const std::vector<PixelRect>& keep_sharp, ImageRgb8& out,
                  std::vector<std::uint8_t>& luma, int threads) {
  out.resize(width, height);
  const auto w = static_cast<std::size_t>(width);
  const std::size_t pixels = w * static_cast<std::size_t>(height);
  const int bands = std::clamp(threads, 1, std::max(1, height / 16));
  // luma rows, tag rows, then a row of edge flags per band
  luma.resize(2 * pixels + w * static_cast<std::size_t>(bands));
  std::uint8_t* alpha = luma.data() + pixels;
  auto band_rows = [&](int b, int& y0, int& y1) {
    y0 = height * b / bands;
    y1 = height * (b + 1) / bands;
  };
  // the bands split the rows; the filter starts only once every row is converted, since
  // it reads a few rows above and below its own
  auto in_parallel = [&](auto&& work) {
    std::vector<std::thread> helpers;
    for (int b = 1; b < bands; ++b) helpers.emplace_back([&work, b] { work(b); });
    work(0);
    for (std::thread& t : helpers) t.join();
  };
  in_parallel([&](int b) {
    int y0 = 0;
    int y1 = 0;
    band_rows(b, y0, y1);
    convertRows(rgba, width, height, y0, y1, out, luma.data(), alpha);
  });
  if (!antialias || width < 3 || height < 3) return;
  const Frame frame{rgba, luma.data(), width, height};
  in_parallel([&](int b) {
    int y0 = 0;
    int y1 = 0;
    band_rows(b, y0, y1);
    filterRows(frame, alpha, y0, y1, keep_sharp, out, alpha + pixels + w * static_cast<std::size_t>(b));
  });
}

}  // namespace pushsim::engine
