// The CPU reference as a Backend: reference, reference-phong, reference-float,
// reference-phong-float (docs/case-format.md), with a coverage profile so that the reference can
// match each Mesa driver's coverage rules (llvmpipe by default, softpipe for osmesa-softpipe).
#pragma once

#include <memory>
#include <string>

#include "harness/backends/backend.h"
#include "reference_impl/coverage_profile.h"
#include "reference_impl/deliberate_mistakes.h"
#include "reference_impl/modelled_deviations.h"

namespace glc {

// nullptr unless `name` is one of the four reference variants. `mistakes` (none by default, which
// is OpenGL 2.1) makes the reference commit a student's error on purpose, for the grader's
// diagnosis (harness/grade/diagnosis.h). `deviations` (none by default) makes it depart from GL
// the way a Mesa driver is measured to, for explore's explanation of a disagreement
// (harness/explore/deviation_models.h).
std::unique_ptr<Backend> make_reference_backend(
    const std::string& name, CoverageProfile profile = CoverageProfile::llvmpipe(),
    const DeliberateMistakes& mistakes = {}, const ModelledDeviations& deviations = {});

}  // namespace glc
