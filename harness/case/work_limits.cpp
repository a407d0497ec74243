#include "harness/case/work_limits.h"

#include <vector>

#include "harness/case/load_case.h"
#include "harness/case/validate.h"

namespace glc {
namespace {

// 1048576 -> "1,048,576": limits are read by people.
std::string grouped(std::uint64_t n) {
  std::string digits = std::to_string(n), out;
  for (std::size_t i = 0; i < digits.size(); ++i) {
    if (i > 0 && (digits.size() - i) % 3 == 0) out += ',';
    out += digits[i];
  }
  return out;
}

[[noreturn]] void over_limit(const std::string& file, const YAML::Node& at, const std::string& what,
                             std::uint64_t limit) {
  const Location l = location_of(at);
  throw CaseError(
      file, l.line, l.column,
      what + ", more than the limit of " + grouped(limit) + " (cases/README.md \"Limits\")");
}

}  // namespace

void check_yaml_size(const YAML::Node& root, const std::string& file) {
  // Depth-first with an explicit stack: the nesting depth is the file's, not the call stack's.
  std::vector<YAML::Node> pending{root};
  std::uint64_t seen = 0;
  while (!pending.empty()) {
    const YAML::Node node = pending.back();
    pending.pop_back();
    if (++seen > kMaxYamlNodes)
      over_limit(file, node,
                 "by this node the case has " + grouped(seen) +
                     " YAML nodes (an alias counts each time it is used)",
                 kMaxYamlNodes);
    if (node.IsSequence()) {
      for (const YAML::Node& child : node) pending.push_back(child);
    } else if (node.IsMap()) {
      for (const auto& entry : node) {
        pending.push_back(entry.first);
        pending.push_back(entry.second);
      }
    }
  }
}

std::uint64_t triangle_count(Primitive primitive, std::uint64_t n) {
  switch (primitive) {
    case Primitive::triangles:
      return n / 3;
    case Primitive::quads:
      return n / 4 * 2;
    case Primitive::quad_strip:
      return n < 4 ? 0 : (n - 2) / 2 * 2;
    case Primitive::triangle_strip:
    case Primitive::triangle_fan:
    case Primitive::polygon:
      return n < 3 ? 0 : n - 2;
  }
  return 0;
}

void WorkTally::add(std::uint64_t vertices, std::uint64_t triangles, const YAML::Node& at) {
  vertices_ += vertices;
  triangles_ += triangles;
  if (vertices_ > kMaxVertices)
    over_limit(file_, at,
               "with this draw the case has " + grouped(vertices_) +
                   " vertices (after meshes and aliases)",
               kMaxVertices);
  if (triangles_ > kMaxTriangles)
    over_limit(file_, at,
               "with this draw the case has " + grouped(triangles_) +
                   " triangles (after meshes and aliases)",
               kMaxTriangles);
}

void check_pixel_draws(int width, int height, const YAML::Node& draws, const std::string& file) {
  const std::uint64_t pixels = std::uint64_t(width) * std::uint64_t(height);
  const std::uint64_t work = pixels * draws.size();
  if (work > kMaxPixelDraws)
    over_limit(file, draws,
               std::to_string(draws.size()) + " draws on " + std::to_string(width) + " x " +
                   std::to_string(height) + " pixels make " + grouped(work) + " pixel-draws",
               kMaxPixelDraws);
}

}  // namespace glc
