// The `expect:` block into Expectations (validated already; backend names checked there).
#pragma once

#include <string>

#include <yaml-cpp/yaml.h>

#include "harness/case/expectations.h"
#include "scene/backend_names.h"

namespace glc {

// reference_only: some draw uses specular_model: reflection; comparisons naming a backend that
// cannot render it (as `backends` says) are refused. A probe must lie inside the framebuffer
// of width x height pixels.
Expectations build_expectations(const YAML::Node& expect, bool reference_only,
                                const std::string& file, const BackendVocabulary& backends,
                                int width, int height);

}  // namespace glc
