// What a YAML scalar means, resolved by the YAML 1.2 core schema, which is what YAML language
// servers (and so cases/schema.json) assume. yaml-cpp's own as<bool>() follows YAML 1.1 and would
// take "yes" and "off" as booleans; the loader and the schema must agree, so the loader uses this.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace glc {

enum class ScalarType { null, boolean, number, not_finite, string };

struct ScalarValue {
  ScalarType type = ScalarType::string;
  double number = 0;      // number and not_finite
  bool integral = false;  // number with no fractional part (JSON Schema's "integer")
  bool boolean = false;
};

// node must be a scalar or null. Quoted scalars are always strings.
ScalarValue resolve_scalar(const YAML::Node& node);

// How a node reads in a message: the scalar's text, or "a list" / "a mapping" / "nothing".
std::string describe_node(const YAML::Node& node);
// A scalar as a message shows a number: as written, unquoted, shortened as describe_node does.
std::string shown_scalar(const YAML::Node& node);

}  // namespace glc
