// YAML case file -> Scene (docs/case-format.md). Every unstated value takes the GL default; values
// GL rejects are rejected here with the GL error's name.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include "harness/case/expectations.h"
#include "scene/backend_names.h"
#include "scene/scene.h"

namespace glc {

// A rejected case: printed as "FILE:LINE:COL: message" (1-based line and column).
struct CaseError : std::runtime_error {
  std::string file;
  int line = 0;
  int column = 0;
  std::string message;
  CaseError(std::string file, int line, int column, std::string message);
};

struct CaseWarning {
  std::string file;
  int line = 0;
  int column = 0;
  std::string message;
  std::string to_string() const;  // "FILE:LINE:COL: warning: message"
};

struct LoadedCase {
  std::string name;  // path under cases/ without .yaml
  std::string path;
  std::string description;
  std::vector<std::string> tags;  // folder name first, then the case's own tags
  Scene scene;
  Expectations expect;
  std::vector<CaseWarning> warnings;
};

// cases_root is used to derive the name; a file outside it is named by its stem. Backend names
// in `expect:` are checked against `backends` (the catalog's, harness/backends/catalog.h).
LoadedCase load_case(const std::string& path, const std::string& cases_root,
                     const BackendVocabulary& backends);

}  // namespace glc
