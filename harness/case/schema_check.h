// Checks a YAML document against a JSON Schema (the draft-07 keywords cases/schema.json uses),
// independently of the loader's own validation, so a test can prove that what the loader accepts
// the schema accepts too, and what the schema rejects the loader rejects. Scalars are typed by
// the YAML 1.2 core schema, as YAML language servers type them.
#pragma once

#include <optional>
#include <string>

#include <yaml-cpp/yaml.h>

namespace glc {

// nullopt when `document` is valid; otherwise where and why not (e.g. "/draws/0/mesh: ...").
// A schema keyword this checker does not know is reported as an error, never skipped.
std::optional<std::string> schema_violation(const YAML::Node& document, const YAML::Node& schema);

}  // namespace glc
