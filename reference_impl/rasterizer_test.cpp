// Coverage rules of the rasterizer (spec 3.5.1) under both profiles: shared edges give every
// pixel exactly once, ties go where the profile's rule says, snapping rounds ties to even.
#include "reference_impl/rasterizer.h"

#include <cmath>
#include <random>
#include <vector>

#include <catch2/catch.hpp>

namespace glc {
namespace {

struct Pt {
  double x, y;
};

// How many triangles cover each pixel of a w x h window.
struct CoverageCount {
  int w, h;
  std::vector<int> count;
  CoverageCount(int width, int height) : w(width), h(height), count(std::size_t(w) * h, 0) {}
  void add(Pt a, Pt b, Pt c, const CoverageProfile& p) {
    const TriangleCoverage t(
        {snap_point(a.x, a.y, p), snap_point(b.x, b.y, p), snap_point(c.x, c.y, p)}, p);
    rasterize_triangle(t, w, h, [&](int x, int y) { ++count[std::size_t(y) * w + x]; });
  }
  int at(int x, int y) const { return count[std::size_t(y) * w + x]; }
  int max() const { return *std::max_element(count.begin(), count.end()); }
};

std::vector<CoverageProfile> profiles() {
  return {CoverageProfile::llvmpipe(), CoverageProfile::softpipe()};
}

// Distance from point p to the infinite line through a and b.
double line_distance(Pt p, Pt a, Pt b) {
  const double dx = b.x - a.x, dy = b.y - a.y;
  return std::abs(dx * (p.y - a.y) - dy * (p.x - a.x)) / std::hypot(dx, dy);
}

TEST_CASE("a fan of 16 triangles covers each pixel of its 16-gon exactly once", "[raster]") {
  for (const CoverageProfile& p : profiles()) {
    // A centre on a pixel centre (ties at every spoke) and one off the grid.
    for (Pt centre : {Pt{32.5, 32.5}, Pt{31.3, 32.7}}) {
      CoverageCount cc(64, 64);
      std::vector<Pt> rim;
      for (int i = 0; i < 16; ++i) {
        const double a = 2 * M_PI * i / 16;
        rim.push_back({centre.x + 28 * std::cos(a), centre.y + 28 * std::sin(a)});
      }
      for (int i = 0; i < 16; ++i) cc.add(centre, rim[i], rim[(i + 1) % 16], p);
      CHECK(cc.max() == 1);
      // Every pixel centre clearly inside the 16-gon (0.01 px from its rim) is drawn.
      int inside = 0;
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          const Pt c{x + 0.5, y + 0.5};
          bool clearly_inside = true;
          for (int i = 0; i < 16; ++i) {
            const Pt a = rim[i], b = rim[(i + 1) % 16];
            const double side = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
            if (side <= 0 || line_distance(c, a, b) < 0.01) clearly_inside = false;
          }
          if (!clearly_inside) continue;
          ++inside;
          CHECK(cc.at(x, y) == 1);
        }
      CHECK(inside > 2000);  // about pi 28^2 = 2463 pixels
    }
  }
}

TEST_CASE("a full-viewport quad covers every pixel exactly once", "[raster]") {
  for (const CoverageProfile& p : profiles()) {
    CoverageCount cc(37, 23);
    cc.add({0, 0}, {37, 0}, {37, 23}, p);
    cc.add({0, 0}, {37, 23}, {0, 23}, p);
    for (int y = 0; y < 23; ++y)
      for (int x = 0; x < 37; ++x) REQUIRE(cc.at(x, y) == 1);
  }
}

// An n x n grid of vertices over the whole window, jittered by less than a quarter of a cell
// (so every cell stays convex and the mesh never folds), each cell split along a random
// diagonal with a random winding: a mesh whose union is the window.
void random_mesh(CoverageCount& cc, const CoverageProfile& p, std::mt19937& rng, double jitter,
                 bool on_half_pixels) {
  const int n = 12;
  std::uniform_real_distribution<double> u(-jitter, jitter);
  std::vector<Pt> v;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      double x = double(cc.w) * i / n, y = double(cc.h) * j / n;
      if (i > 0 && i < n) x += u(rng);
      if (j > 0 && j < n) y += u(rng);
      if (on_half_pixels) x = std::round(x * 2) / 2, y = std::round(y * 2) / 2;
      v.push_back({x, y});
    }
  auto at = [&](int i, int j) { return v[std::size_t(j) * (n + 1) + i]; };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const Pt a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
      const bool flip_winding = rng() % 2 == 1;
      if (rng() % 2 == 0) {
        flip_winding ? cc.add(a, c, b, p) : cc.add(a, b, c, p);
        flip_winding ? cc.add(a, d, c, p) : cc.add(a, c, d, p);
      } else {
        flip_winding ? cc.add(a, d, b, p) : cc.add(a, b, d, p);
        flip_winding ? cc.add(b, d, c, p) : cc.add(b, c, d, p);
      }
    }
}

TEST_CASE("random meshes cover every pixel exactly once", "[raster]") {
  std::mt19937 rng(20261214);
  for (const CoverageProfile& p : profiles())
    for (bool on_half_pixels : {false, true})
      for (int trial = 0; trial < 20; ++trial) {
        CoverageCount cc(64, 48);
        random_mesh(cc, p, rng, 0.9, on_half_pixels);
        int wrong = 0;
        for (int c : cc.count) wrong += c != 1;
        INFO("trial " << trial << " on_half_pixels " << on_half_pixels);
        REQUIRE(wrong == 0);
      }
}

// The pixels of a rectangle whose edges run exactly through pixel centres: x = 2.5 and 6.5
// (centres of columns 2 and 6), y = 3.5 and 7.5 (rows 3 and 7).
std::vector<std::pair<int, int>> rectangle_pixels(const CoverageProfile& p) {
  CoverageCount cc(10, 10);
  cc.add({2.5, 3.5}, {6.5, 3.5}, {6.5, 7.5}, p);
  cc.add({2.5, 3.5}, {6.5, 7.5}, {2.5, 7.5}, p);
  std::vector<std::pair<int, int>> covered;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 10; ++x)
      if (cc.at(x, y) == 1) covered.push_back({x, y});
  return covered;
}

TEST_CASE("llvmpipe's rule takes centres on bottom and left edges, not top and right", "[raster]") {
  const auto covered = rectangle_pixels(CoverageProfile::llvmpipe());
  REQUIRE(covered.size() == 16);
  CHECK(covered.front() == std::pair{2, 3});  // bottom-left corner: left and bottom edges in
  CHECK(covered.back() == std::pair{5, 6});   // top row 7 and right column 6 out
}

TEST_CASE("softpipe's rule takes centres on bottom and right edges, not top and left", "[raster]") {
  const auto covered = rectangle_pixels(CoverageProfile::softpipe());
  REQUIRE(covered.size() == 16);
  CHECK(covered.front() == std::pair{3, 3});
  CHECK(covered.back() == std::pair{6, 6});
}

TEST_CASE("centres on a sloped shared edge go to the triangle on the profile's side", "[raster]") {
  // The diagonal x + y = 9 runs through the centres with px + py = 8.
  for (const CoverageProfile& p : profiles()) {
    CoverageCount lower(10, 10), upper(10, 10);
    lower.add({0.5, 0.5}, {8.5, 0.5}, {0.5, 8.5}, p);
    upper.add({8.5, 0.5}, {8.5, 8.5}, {0.5, 8.5}, p);
    // Interior to the right of the diagonal (upper-right triangle): llvmpipe's left-edge case.
    const bool upper_takes_it = p.fill_rule == CoverageProfile::FillRule::bottom_left;
    for (int x = 1; x <= 7; ++x) {
      const int y = 8 - x;
      INFO("pixel " << x << "," << y);
      CHECK(lower.at(x, y) == (upper_takes_it ? 0 : 1));
      CHECK(upper.at(x, y) == (upper_takes_it ? 1 : 0));
    }
  }
}

TEST_CASE("llvmpipe snaps x - 1/2 to 1/256 with ties to even", "[raster]") {
  const CoverageProfile p = CoverageProfile::llvmpipe();
  // (x - 1/2) * 256 = 1024.5 rounds down to 1024; 1025.5 rounds up to 1026.
  CHECK(snap(4.5 + 1.0 / 512, p) == 1024);
  CHECK(snap(4.5 + 3.0 / 512, p) == 1026);
  CHECK(snap(4.5f + 1.0f / 512, p) == 1024);
  CHECK(snap(-0.5 - 1.0 / 512, p) == -256);
  // A left edge at x = 4.5 + 1/512 snaps onto column 4's centre and takes it (left edge tie);
  // at 4.5 + 3/512 it snaps past the centre and leaves it; softpipe does not snap at all.
  auto column4 = [](double x, const CoverageProfile& profile) {
    CoverageCount cc(10, 10);
    cc.add({x, 0}, {9, 0}, {x, 9}, profile);
    return cc.at(4, 2);
  };
  CHECK(column4(4.5 + 1.0 / 512, p) == 1);
  CHECK(column4(4.5 + 3.0 / 512, p) == 0);
  CHECK(column4(4.5 + 1.0 / 512, CoverageProfile::softpipe()) == 0);
}

TEST_CASE("a degenerate triangle covers nothing, even on pixel centres", "[raster]") {
  for (const CoverageProfile& p : profiles()) {
    CoverageCount cc(10, 10);
    cc.add({0.5, 0.5}, {4.5, 4.5}, {8.5, 8.5}, p);
    CHECK(cc.max() == 0);
  }
}

}  // namespace
}  // namespace glc
