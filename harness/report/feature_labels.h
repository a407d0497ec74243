// A Scene's Features as short labels with the OpenGL 2.1 section each one exercises, shown next
// to every report row so that a number leads to the spec text behind it.
#pragma once

#include <string>
#include <vector>

#include "scene/features.h"

namespace glc {

// e.g. {"lighting 2.14.1", "lights 0,1", "spot 2.14.1", "flat 2.14.7"}.
std::vector<std::string> feature_labels(const Features& features);

}  // namespace glc
