#include "ground_truth/analytic_surface.h"

#include <algorithm>
#include <cmath>

namespace glc {
namespace {

// The roots of |o + t d|^2 = r^2, smaller first; nullopt when the ray misses.
std::optional<std::pair<double, double>> sphere_roots(const glm::dvec3& o, const glm::dvec3& d,
                                                      double r) {
  const double a = glm::dot(d, d);
  const double b = glm::dot(o, d);
  const double c = glm::dot(o, o) - r * r;
  const double disc = b * b - a * c;
  if (a == 0 || disc < 0) return std::nullopt;
  // The stable form of the quadratic's roots: no cancellation between -b and the root.
  const double q = -(b + std::copysign(std::sqrt(disc), b));
  double t0 = q / a;
  double t1 = q != 0 ? c / q : t0;
  if (t0 > t1) std::swap(t0, t1);
  return std::pair{t0, t1};
}

std::optional<SurfaceHit> hit_sphere(const AnalyticSurface& s, const glm::dvec3& o,
                                     const glm::dvec3& d, double t_min, double t_max) {
  const auto roots = sphere_roots(o, d, s.radius);
  if (!roots) return std::nullopt;
  for (double t : {roots->first, roots->second}) {
    if (t < t_min || t > t_max) continue;
    const glm::dvec3 p = o + t * d;
    return SurfaceHit{t, p, glm::normalize(p)};
  }
  return std::nullopt;
}

// (|p|^2 + R^2 - r^2)^2 - 4 R^2 (x^2 + y^2): negative inside the tube.
double torus_function(const AnalyticSurface& s, const glm::dvec3& p) {
  const double R = s.major_radius, r = s.minor_radius;
  const double k = glm::dot(p, p) + R * R - r * r;
  return k * k - 4 * R * R * (p.x * p.x + p.y * p.y);
}

std::optional<SurfaceHit> hit_torus(const AnalyticSurface& s, const glm::dvec3& o,
                                    const glm::dvec3& d, double t_min, double t_max) {
  const auto bound = sphere_roots(o, d, s.major_radius + s.minor_radius);
  if (!bound) return std::nullopt;
  const double lo = std::max(t_min, bound->first), hi = std::min(t_max, bound->second);
  if (lo > hi) return std::nullopt;
  constexpr int kSteps = 1024;
  double a = lo, fa = torus_function(s, o + lo * d);
  for (int i = 1; i <= kSteps; ++i) {
    const double grid_b = lo + (hi - lo) * i / kSteps;
    const double fb = torus_function(s, o + grid_b * d);
    if ((fa > 0) != (fb > 0)) {
      double b = grid_b;
      for (int k = 0; k < 100 && b - a > 0; ++k) {
        const double m = a + (b - a) / 2;
        if (m <= a || m >= b) break;
        if ((torus_function(s, o + m * d) > 0) == (fa > 0))
          a = m;
        else
          b = m;
      }
      const double t = a + (b - a) / 2;
      const glm::dvec3 p = o + t * d;
      // The tube's centre line point nearest p; the normal points from it to p.
      const glm::dvec2 xy{p.x, p.y};
      const double rho = glm::length(xy);
      const glm::dvec3 centre =
          rho > 0 ? glm::dvec3(s.major_radius * xy / rho, 0.0) : glm::dvec3(s.major_radius, 0, 0);
      return SurfaceHit{t, p, glm::normalize(p - centre)};
    }
    a = grid_b;
    fa = fb;
  }
  return std::nullopt;
}

std::optional<SurfaceHit> hit_square(const AnalyticSurface& s, const glm::dvec3& o,
                                     const glm::dvec3& d, double t_min, double t_max) {
  if (d.z == 0) return std::nullopt;
  const double t = -o.z / d.z;
  if (t < t_min || t > t_max) return std::nullopt;
  const glm::dvec3 p = o + t * d;
  const double h = s.size / 2;
  if (std::abs(p.x) > h || std::abs(p.y) > h) return std::nullopt;
  return SurfaceHit{t, {p.x, p.y, 0}, {0, 0, 1}};
}

}  // namespace

std::optional<SurfaceHit> intersect(const AnalyticSurface& surface, const glm::dvec3& origin,
                                    const glm::dvec3& direction, double t_min, double t_max) {
  switch (surface.kind) {
    case AnalyticSurface::Kind::sphere:
      return hit_sphere(surface, origin, direction, t_min, t_max);
    case AnalyticSurface::Kind::torus:
      return hit_torus(surface, origin, direction, t_min, t_max);
    case AnalyticSurface::Kind::square:
      return hit_square(surface, origin, direction, t_min, t_max);
  }
  return std::nullopt;
}

}  // namespace glc
