#include "harness/case/scalars.h"

#include <cmath>
#include <limits>
#include <regex>

namespace glc {
namespace {

// The YAML 1.2 core schema's tag resolution (YAML 1.2.2, section 10.3.2).
const std::regex kNull("~|null|Null|NULL|");
const std::regex kTrue("true|True|TRUE");
const std::regex kFalse("false|False|FALSE");
const std::regex kDecimalInt("[-+]?[0-9]+");
const std::regex kOctalInt("0o[0-7]+");
const std::regex kHexInt("0x[0-9a-fA-F]+");
const std::regex kFloat(R"([-+]?(\.[0-9]+|[0-9]+(\.[0-9]*)?)([eE][-+]?[0-9]+)?)");
const std::regex kInfinity(R"([-+]?\.(inf|Inf|INF))");
const std::regex kNan(R"(\.(nan|NaN|NAN))");

ScalarValue number_value(double v) {
  ScalarValue s;
  s.number = v;
  s.type = std::isfinite(v) ? ScalarType::number : ScalarType::not_finite;
  s.integral = std::isfinite(v) && std::floor(v) == v;
  return s;
}

ScalarValue plain_scalar(const std::string& text) {
  ScalarValue s;
  if (std::regex_match(text, kNull)) s.type = ScalarType::null;
  if (std::regex_match(text, kTrue) || std::regex_match(text, kFalse)) {
    s.type = ScalarType::boolean;
    s.boolean = std::regex_match(text, kTrue);
  }
  if (std::regex_match(text, kDecimalInt) || std::regex_match(text, kFloat))
    return number_value(std::strtod(text.c_str(), nullptr));
  if (std::regex_match(text, kOctalInt))
    return number_value(static_cast<double>(std::stoll(text.substr(2), nullptr, 8)));
  if (std::regex_match(text, kHexInt))
    return number_value(static_cast<double>(std::stoll(text.substr(2), nullptr, 16)));
  if (std::regex_match(text, kInfinity))
    return number_value(text[0] == '-' ? -std::numeric_limits<double>::infinity()
                                       : std::numeric_limits<double>::infinity());
  if (std::regex_match(text, kNan)) return number_value(std::numeric_limits<double>::quiet_NaN());
  return s;
}

}  // namespace

ScalarValue resolve_scalar(const YAML::Node& node) {
  if (node.IsNull()) return ScalarValue{ScalarType::null};
  const std::string& tag = node.Tag();
  if (tag == "?") return plain_scalar(node.Scalar());
  if (tag == "tag:yaml.org,2002:int" || tag == "tag:yaml.org,2002:float") {
    ScalarValue s = plain_scalar(node.Scalar());
    if (s.type == ScalarType::number || s.type == ScalarType::not_finite) return s;
  }
  return ScalarValue{};
}

std::string describe_node(const YAML::Node& node) {
  if (!node.IsDefined() || node.IsNull()) return "nothing";
  if (node.IsSequence()) return "a list";
  if (node.IsMap()) return "a mapping";
  return "'" + node.Scalar() + "'";
}

}  // namespace glc
