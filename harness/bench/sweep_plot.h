// sweep.svg: one panel per scene (at the largest image size swept), SweepPoint::seconds() on a log
// axis against RMSE from the ground truth on a log axis. Colour is the shading (flat, Gouraud,
// Phong), the marker the backend; the Pareto front of each panel is drawn as a line and only its
// points are labelled, each label placed where it overlaps no other label, marker or the frame.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/sweep_run.h"

namespace glc {

std::string sweep_svg(const std::vector<SweepPoint>& points);

}  // namespace glc
