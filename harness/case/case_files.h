// Where cases are: every .yaml file under the paths a user names.
#pragma once

#include <string>
#include <vector>

namespace glc {

// Case files under `paths` (files, or folders searched recursively), sorted by path; a path
// that does not exist throws std::invalid_argument.
std::vector<std::string> discover_case_files(const std::vector<std::string>& paths);

}  // namespace glc
