// The reference rendered in this process, for what the grader compares a student's image with
// besides the item's expected render: the accepted variants (grade_credit.h) and the catalogue
// of mistakes (diagnosis.h). The cases are the rubric's, within the loader's work limits; the
// coverage is llvmpipe's, as the expected render's.
#pragma once

#include <optional>
#include <string>

#include "reference_impl/deliberate_mistakes.h"
#include "scene/image.h"
#include "scene/scene.h"

namespace glc {

// nullopt when `backend` is no reference variant.
std::optional<Image> render_reference_in_process(const Scene& scene, const std::string& backend,
                                                 const DeliberateMistakes& mistakes = {});

}  // namespace glc
