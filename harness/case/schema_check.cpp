#include "harness/case/schema_check.h"

#include <regex>
#include <set>

#include "harness/case/scalars.h"

namespace glc {
namespace {

using Violation = std::optional<std::string>;

Violation check(const YAML::Node& doc, const YAML::Node& schema, const std::string& where);

std::string json_type_of(const YAML::Node& n) {
  if (n.IsMap()) return "object";
  if (n.IsSequence()) return "array";
  const ScalarValue v = resolve_scalar(n);
  switch (v.type) {
    case ScalarType::null:
      return "null";
    case ScalarType::boolean:
      return "boolean";
    case ScalarType::number:
      return v.integral ? "integer" : "number";
    case ScalarType::not_finite:
      return "number";  // as JSON Schema validators take .nan, .inf
    case ScalarType::string:
      return "string";
  }
  return "string";
}

bool has_type(const YAML::Node& n, const std::string& type) {
  const std::string actual = json_type_of(n);
  return actual == type || (type == "number" && actual == "integer");
}

// JSON equality of a document scalar and a schema scalar (enum, const).
bool equal_scalars(const YAML::Node& a, const YAML::Node& b) {
  if (!a.IsScalar() || !b.IsScalar()) return false;
  const ScalarValue x = resolve_scalar(a);
  const ScalarValue y = resolve_scalar(b);
  if (x.type != y.type) return false;
  if (x.type == ScalarType::number) return x.number == y.number;
  return a.Scalar() == b.Scalar();
}

double num(const YAML::Node& n) {
  return resolve_scalar(n).number;
}

Violation check_number(const YAML::Node& doc, const std::string& key, const YAML::Node& limit,
                       const std::string& where) {
  if (!doc.IsScalar() || !has_type(doc, "number")) return std::nullopt;
  const double v = num(doc);
  const double l = num(limit);
  const bool ok = key == "minimum"            ? v >= l
                  : key == "maximum"          ? v <= l
                  : key == "exclusiveMinimum" ? v > l
                                              : v < l;
  if (ok) return std::nullopt;
  return where + ": " + doc.Scalar() + " violates " + key + " " + limit.Scalar();
}

Violation check_object(const YAML::Node& doc, const YAML::Node& schema, const std::string& where) {
  if (!doc.IsMap()) return std::nullopt;
  const YAML::Node properties = schema["properties"];
  const bool closed =
      schema["additionalProperties"] && schema["additionalProperties"].Scalar() == "false";
  for (const auto& entry : doc) {
    const std::string key = entry.first.Scalar();
    if (properties && properties[key]) {
      if (Violation v = check(entry.second, properties[key], where + "/" + key)) return v;
    } else if (closed) {
      return where + ": additional property '" + key + "'";
    }
  }
  if (const YAML::Node required = schema["required"])
    for (const YAML::Node& r : required)
      if (!doc[r.Scalar()]) return where + ": missing required '" + r.Scalar() + "'";
  return std::nullopt;
}

Violation check_array(const YAML::Node& doc, const YAML::Node& schema, const std::string& where) {
  if (!doc.IsSequence()) return std::nullopt;
  if (schema["minItems"] && doc.size() < num(schema["minItems"]))
    return where + ": fewer than " + schema["minItems"].Scalar() + " items";
  if (schema["maxItems"] && doc.size() > num(schema["maxItems"]))
    return where + ": more than " + schema["maxItems"].Scalar() + " items";
  if (const YAML::Node items = schema["items"])
    for (std::size_t i = 0; i < doc.size(); ++i)
      if (Violation v = check(doc[i], items, where + "/" + std::to_string(i))) return v;
  return std::nullopt;
}

int count_valid(const YAML::Node& doc, const YAML::Node& alternatives, const std::string& where) {
  int valid = 0;
  for (const YAML::Node& alternative : alternatives)
    if (!check(doc, alternative, where)) ++valid;
  return valid;
}

Violation check_keyword(const YAML::Node& doc, const std::string& key, const YAML::Node& value,
                        const std::string& where) {
  static const std::set<std::string> annotations = {
      "$schema",  "title", "description", "properties", "additionalProperties",
      "required", "items", "minItems",    "maxItems"};
  if (annotations.count(key)) return std::nullopt;
  if (key == "type")
    return has_type(doc, value.Scalar())
               ? Violation{}
               : where + ": expected " + value.Scalar() + ", got " + json_type_of(doc);
  if (key == "enum") {
    for (const YAML::Node& e : value)
      if (equal_scalars(doc, e)) return std::nullopt;
    return where + ": '" + (doc.IsScalar() ? doc.Scalar() : "?") + "' is not in enum";
  }
  if (key == "const")
    return equal_scalars(doc, value) ? Violation{} : where + ": not the const " + value.Scalar();
  if (key == "minimum" || key == "maximum" || key == "exclusiveMinimum" ||
      key == "exclusiveMaximum")
    return check_number(doc, key, value, where);
  if (key == "pattern")
    return !doc.IsScalar() || std::regex_search(doc.Scalar(), std::regex(value.Scalar()))
               ? Violation{}
               : where + ": does not match " + value.Scalar();
  if (key == "oneOf")
    return count_valid(doc, value, where) == 1 ? Violation{} : where + ": not exactly one of oneOf";
  if (key == "anyOf")
    return count_valid(doc, value, where) >= 1 ? Violation{} : where + ": none of anyOf";
  return where + ": schema keyword '" + key + "' is not understood by this checker";
}

Violation check(const YAML::Node& doc, const YAML::Node& schema, const std::string& where) {
  for (const auto& entry : schema)
    if (Violation v = check_keyword(doc, entry.first.Scalar(), entry.second, where)) return v;
  if (Violation v = check_object(doc, schema, where)) return v;
  return check_array(doc, schema, where);
}

}  // namespace

std::optional<std::string> schema_violation(const YAML::Node& document, const YAML::Node& schema) {
  return check(document, schema, "");
}

}  // namespace glc
