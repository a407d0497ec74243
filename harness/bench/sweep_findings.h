// What the sweep's numbers say (`glconform bench --sweep` prints it; docs/accuracy.md commits
// it): per scene and image size, and per family of backends that share a pipeline (the double
// reference, the float reference, Mesa), where each shading method stops paying, the time each
// needs to reach one error, and the error each reaches within one time.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/sweep_run.h"

namespace glc {

// Points on the Pareto front of (SweepPoint::seconds(), RMSE) among `points`: none is both faster
// and more accurate (by 0.005 LSB, the tables' precision). Indices into `points`, fastest first;
// failed points are never on it.
std::vector<std::size_t> pareto_front(const std::vector<const SweepPoint*>& points);

// The sentences, one per line, e.g. "sphere 256px, reference (double): Gouraud needs 128 slices
// to reach the RMSE Phong has at 8 (0.42 LSB), at 3.1x the time", for each tessellation of the
// better method until the cheaper one no longer reaches it; and where each method stops paying
// (the next tessellation buys less than 10% of the RMSE).
std::string sweep_findings(const std::vector<SweepPoint>& points);

// Markdown: for each scene x size x family, the time each shading needs to reach the best RMSE
// every shading reaches (equal error), and the best RMSE each reaches within the time Phong
// takes at each tessellation (equal time).
std::string sweep_trade_tables(const std::vector<SweepPoint>& points);

}  // namespace glc
