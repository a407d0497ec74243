// The files of `glconform bench --sweep`: sweep.csv (one row per point, failed ones with their
// status and no numbers), sweep.md (per scene and size, a table of methods x tessellations) and
// sweep.svg (error against time, sweep_plot.h).
#pragma once

#include <string>
#include <vector>

#include "harness/bench/sweep_run.h"

namespace glc {

// Header: scene,slices,size,backend,shading,precision,triangles,threads,repeat,status,
// wall_median_ms,wall_min_ms,wall_max_ms,cpu_ms,rmse_lsb,max_lsb,share_over_2lsb,worst_x,
// worst_y,worst_actual,worst_truth,compared_pixels,silhouette_pixels,renderer.
std::string sweep_csv(const std::vector<SweepPoint>& points);

std::string sweep_markdown(const std::vector<SweepPoint>& points);

}  // namespace glc
