#include "harness/coverage/polygon_groups.h"

namespace glc {

std::vector<std::vector<std::size_t>> polygon_groups(Primitive primitive, std::size_t n) {
  std::vector<std::vector<std::size_t>> groups;
  switch (primitive) {
    case Primitive::triangles:
      for (std::size_t i = 0; i + 3 <= n; i += 3) groups.push_back({i, i + 1, i + 2});
      break;
    case Primitive::triangle_strip:
      for (std::size_t i = 0; i + 3 <= n; ++i) groups.push_back({i, i + 1, i + 2});
      break;
    case Primitive::triangle_fan:
      for (std::size_t i = 1; i + 2 <= n; ++i) groups.push_back({0, i, i + 1});
      break;
    case Primitive::quads:
      for (std::size_t i = 0; i + 4 <= n; i += 4) groups.push_back({i, i + 1, i + 2, i + 3});
      break;
    case Primitive::quad_strip:
      // Vertices 2k, 2k+1, 2k+3, 2k+2 bound the k-th quad (spec figure 2.4).
      for (std::size_t i = 0; i + 4 <= n; i += 2) groups.push_back({i, i + 1, i + 3, i + 2});
      break;
    case Primitive::polygon:
      if (n >= 3) {
        groups.emplace_back();
        for (std::size_t i = 0; i < n; ++i) groups.back().push_back(i);
      }
      break;
  }
  return groups;
}

}  // namespace glc
