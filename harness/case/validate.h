// Checks a parsed case against the key table (key_spec.h) before anything is built from it, so
// that the builders read only well-formed values. The first problem, in document order, is
// thrown as a CaseError at the offending key or value.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "harness/case/key_spec.h"
#include "harness/text/numbers.h"
#include "scene/backend_names.h"

namespace glc {

// Backend names are checked against `backends`.
void validate_node(const YAML::Node& node, const Spec& spec, const std::string& file,
                   const BackendVocabulary& backends);

// The YAML mark as 1-based line and column (yaml-cpp's are 0-based).
struct Location {
  int line = 1;
  int column = 1;
};
Location location_of(const YAML::Node& node);

}  // namespace glc
