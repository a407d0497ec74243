// Where cases are: every .yaml file under the paths a user names.
#pragma once

#include <string>
#include <vector>

namespace glc {

// Case files under `paths` (files, or folders searched recursively), sorted by path. Links to
// folders are not followed, and entries that are not .yaml files are skipped, as are .yaml
// links to nothing. Throws std::invalid_argument, before anything is run, for a path that does
// not exist, and for what would be a case but cannot be examined: a named path or a .yaml entry
// that is a symbolic link loop ("PATH: symbolic link loop, expected a case file or folder"), or
// a folder that cannot be read; an unreadable case file is refused when it is loaded, the same
// way (docs/architecture.md "run": exit 2).
std::vector<std::string> discover_case_files(const std::vector<std::string>& paths);

}  // namespace glc
