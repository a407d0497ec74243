// Reads a case file into a YAML tree, refusing what yaml-cpp would accept silently: a duplicate
// key (yaml-cpp keeps the last), a second document. Syntax errors become CaseErrors at their mark.
#pragma once

#include <cstdint>
#include <string>

#include <yaml-cpp/yaml.h>

namespace glc {

// The largest case file read (cases/README.md): the suite's largest is a few kilobytes.
inline constexpr std::uintmax_t kMaxCaseFileBytes = 4u << 20;

// Refuses anything but a regular file within kMaxCaseFileBytes, and text that is not UTF-8.
YAML::Node read_case_yaml(const std::string& path);

// The same from text already read; `path` names it in errors.
YAML::Node parse_case_yaml(const std::string& text, const std::string& path);

}  // namespace glc
