#include "harness/case/validate.h"

#include <algorithm>
#include <cmath>

#include "harness/case/load_case.h"
#include "harness/case/nearest.h"
#include "harness/case/scalars.h"

namespace glc {

Location location_of(const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.is_null()) return {};
  return {mark.line + 1, mark.column + 1};
}

namespace {

// Where we are: the file, the name messages use for the value, and the value's key (a null
// value has no useful mark of its own: yaml-cpp places it at the next token).
struct Context {
  const std::string& file;
  const BackendVocabulary& backends;  // what a backend name may be
  std::string label;
  YAML::Node key;
};

[[noreturn]] void fail_at(const Context& c, const YAML::Node& at, const std::string& message) {
  const bool use_key = (!at.IsDefined() || at.IsNull() || at.Mark().is_null()) && c.key;
  const Location l = location_of(use_key ? c.key : at);
  throw CaseError(c.file, l.line, l.column, message);
}

void check(const YAML::Node& node, const Spec& spec, const Context& c);

std::string range_message(const std::string& label, const Range& range, const YAML::Node& n) {
  std::string m = label + " must be " + range.describe() + ", got " + shown_scalar(n);
  if (!range.gl_error.empty()) m += " (" + range.gl_error + ")";
  return m;
}

void check_number(const YAML::Node& node, const Spec& spec, const Context& c) {
  if (!node.IsScalar() && !node.IsNull())
    fail_at(c, node, c.label + " must be a number, got " + describe_node(node));
  const ScalarValue v = resolve_scalar(node);
  if (v.type == ScalarType::not_finite)
    fail_at(c, node, c.label + " must be a finite number, got " + shown_scalar(node));
  if (v.type != ScalarType::number)
    fail_at(c, node, c.label + " must be a number, got " + describe_node(node));
  if (spec.kind == Kind::integer && !v.integral)
    fail_at(c, node, c.label + " must be a whole number, got " + shown_scalar(node));
  if (!spec.range.contains(v.number)) fail_at(c, node, range_message(c.label, spec.range, node));
  // The harness hands every value to GL as a float (glMaterialfv, glVertex4f, glLoadMatrixf...),
  // where a larger one becomes infinity, a value whose result spec 2.1.1 leaves unspecified.
  // 0x1.ffffffp127 is half a float step past the largest float: from there, rounding to
  // nearest gives infinity.
  if (!(std::abs(v.number) < 0x1.ffffffp127))
    fail_at(c, node,
            c.label + " must fit in a float, below about 3.4e38 in magnitude (GL takes every " +
                "value as a float, spec 2.1.1), got " + shown_scalar(node));
}

void check_boolean(const YAML::Node& node, const Context& c) {
  if (!node.IsScalar() || resolve_scalar(node).type != ScalarType::boolean)
    fail_at(c, node, c.label + " must be true or false, got " + describe_node(node));
}

void check_backend(const YAML::Node& node, const Context& c) {
  const std::string name = node.Scalar();
  if (c.backends.knows(name)) return;
  if (name.starts_with(kUserShaderPrefix))
    fail_at(c, node, c.label + " '" + name + "' must be glsl:VERTEX_FILE,FRAGMENT_FILE");
  if (name.find(kSubmitSeparator) != std::string::npos) {
    // BACKEND@PATH: say which half is wrong.
    if (std::string problem = submit_name_problem(name); !problem.empty())
      fail_at(c, node, problem + suggestion(name, c.backends.names));
    const std::string base = name.substr(0, name.find(kSubmitSeparator));
    std::string takers;
    for (const std::string& n : c.backends.names)
      if (const std::size_t at = n.find(kSubmitSeparator); at != std::string::npos) {
        const std::string b = n.substr(0, at);
        if (takers.find("'" + b + "'") == std::string::npos)
          takers += (takers.empty() ? "'" : ", '") + b + "'";
      }
    if (c.backends.knows(base))
      fail_at(c, node,
              "backend '" + base + "' takes no submit path ('" + name +
                  "'); the backends that do: " + takers);
  }
  fail_at(c, node, "unknown backend '" + name + "'" + suggestion(name, c.backends.names));
}

void check_string(const YAML::Node& node, const Spec& spec, const Context& c) {
  if (!node.IsScalar() || resolve_scalar(node).type == ScalarType::null)
    fail_at(c, node, c.label + " must be text, got " + describe_node(node));
  // As JSON Schema sees it: a plain 5 or true is a number or a boolean, not text.
  if (resolve_scalar(node).type != ScalarType::string)
    fail_at(c, node,
            c.label + " must be text, got " + shown_scalar(node) + " (quote it to make it text)");
  if (spec.backend_name) check_backend(node, c);
  if (spec.capability_name &&
      std::find(c.backends.capabilities.begin(), c.backends.capabilities.end(), node.Scalar()) ==
          c.backends.capabilities.end())
    fail_at(c, node,
            "unknown capability '" + node.Scalar() + "'" +
                suggestion(node.Scalar(), c.backends.capabilities));
}

void check_enumeration(const YAML::Node& node, const Spec& spec, const Context& c) {
  if (!node.IsScalar())
    fail_at(c, node,
            c.label + " must be a name, got " + describe_node(node) + suggestion("", spec.values));
  const std::string& value = node.Scalar();
  if (std::find(spec.values.begin(), spec.values.end(), value) == spec.values.end())
    fail_at(c, node,
            "unknown value '" + value + "' for " + c.label + suggestion(value, spec.values));
}

std::string count_text(int min_length, int max_length) {
  if (min_length == max_length) return std::to_string(min_length);
  return std::to_string(min_length) + " or " + std::to_string(max_length);
}

void check_vector(const YAML::Node& node, const Spec& spec, const Context& c) {
  const std::string count = count_text(spec.min_length, spec.max_length);
  if (!node.IsSequence())
    fail_at(c, node,
            c.label + " must be a list of " + count + " numbers, got " + describe_node(node));
  const int size = static_cast<int>(node.size());
  if (size < spec.min_length || size > spec.max_length)
    fail_at(c, node, c.label + " must have " + count + " numbers, got " + std::to_string(size));
  for (int i = 0; i < size; ++i) {
    const Spec& element = spec.element.front();
    const std::string label =
        element.label.empty() ? c.label + "[" + std::to_string(i) + "]" : element.label;
    check(node[i], element, Context{c.file, c.backends, label, c.key});
  }
}

void check_list(const YAML::Node& node, const Spec& spec, const Context& c) {
  if (!node.IsSequence()) fail_at(c, node, c.label + " must be a list, got " + describe_node(node));
  if (static_cast<int>(node.size()) < spec.min_length)
    fail_at(c, node, c.label + " must not be empty");
  for (std::size_t i = 0; i < node.size(); ++i)
    check(node[i], spec.element.front(),
          Context{c.file, c.backends, c.label + "[" + std::to_string(i) + "]", c.key});
}

std::vector<std::string> field_names(const Spec& spec) {
  std::vector<std::string> names;
  for (const Field& f : spec.fields) names.push_back(f.name);
  return names;
}

const Field* find_field(const Spec& spec, const std::string& name) {
  for (const Field& f : spec.fields)
    if (f.name == name) return &f;
  return nullptr;
}

std::string joined(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& n : names) text += (text.empty() ? "'" : ", '") + n + "'";
  return text;
}

// Exactly one of spec.exactly_one_of: a second one is reported where it is written.
void check_exactly_one(const YAML::Node& node, const Spec& spec, const Context& c) {
  const std::vector<std::string>& group = spec.exactly_one_of;
  if (group.empty()) return;
  std::string first;
  for (const auto& entry : node) {
    const std::string key = entry.first.Scalar();
    if (std::find(group.begin(), group.end(), key) == group.end()) continue;
    if (first.empty()) {
      first = key;
      continue;
    }
    const Location l = location_of(entry.first);
    throw CaseError(c.file, l.line, l.column,
                    c.label + " has both '" + first + "' and '" + key + "'; give exactly one of " +
                        joined(group));
  }
  if (first.empty()) fail_at(c, node, c.label + " needs one of " + joined(group));
}

void check_object(const YAML::Node& node, const Spec& spec, const Context& c) {
  if (!node.IsMap()) fail_at(c, node, c.label + " must be a mapping, got " + describe_node(node));
  for (const auto& entry : node) {
    if (!entry.first.IsScalar())
      fail_at(c, entry.first, "a key must be a plain name, got " + describe_node(entry.first));
    const std::string key = entry.first.Scalar();
    const Field* field = find_field(spec, key);
    if (!field) {
      const Location l = location_of(entry.first);
      throw CaseError(c.file, l.line, l.column,
                      "unknown key '" + key + "'" + suggestion(key, field_names(spec)));
    }
    const std::string label = field->spec.label.empty() ? key : field->spec.label;
    check(entry.second, field->spec, Context{c.file, c.backends, label, entry.first});
  }
  for (const Field& f : spec.fields)
    if (f.required && !node[f.name])
      fail_at(c, node, c.label + " is missing required key '" + f.name + "'");
  check_exactly_one(node, spec, c);
}

void check_shape(const YAML::Node& node, const Spec& spec, const Context& c) {
  if (node.IsMap()) return check(node, spec.element[0], c);
  if (node.IsSequence()) return check(node, spec.element[1], c);
  fail_at(c, node, c.label + " must be a mapping or a list, got " + describe_node(node));
}

void check(const YAML::Node& node, const Spec& spec, const Context& c) {
  switch (spec.kind) {
    case Kind::number:
    case Kind::integer:
      return check_number(node, spec, c);
    case Kind::boolean:
      return check_boolean(node, c);
    case Kind::string:
      return check_string(node, spec, c);
    case Kind::enumeration:
      return check_enumeration(node, spec, c);
    case Kind::vector:
      return check_vector(node, spec, c);
    case Kind::list:
      return check_list(node, spec, c);
    case Kind::object:
      return check_object(node, spec, c);
    case Kind::shape:
      return check_shape(node, spec, c);
  }
}

}  // namespace

void validate_node(const YAML::Node& node, const Spec& spec, const std::string& file,
                   const BackendVocabulary& backends) {
  if (!node.IsMap()) {
    const Location l = location_of(node);
    throw CaseError(file, l.line, l.column,
                    "a case must be a mapping of keys (description, projection, draws, ...), got " +
                        describe_node(node));
  }
  check(node, spec, Context{file, backends, "case", YAML::Node()});
}

}  // namespace glc
