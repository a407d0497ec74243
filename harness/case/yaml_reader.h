// Reads a case file into a YAML tree, refusing what yaml-cpp would accept silently: a duplicate
// key (yaml-cpp keeps the last), a second document. Syntax errors become CaseErrors at their mark.
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

namespace glc {

YAML::Node read_case_yaml(const std::string& path);

// The same from text already read; `path` names it in errors.
YAML::Node parse_case_yaml(const std::string& text, const std::string& path);

}  // namespace glc
