// What `glconform bench` writes: bench.csv (one row per case x backend that rendered),
// bench.svg (median time on a log scale against the largest difference, one labelled marker
// per row) and the terminal table with each backend's time as a ratio to the reference's.
#pragma once

#include <string>
#include <vector>

#include "harness/bench/bench_sweep.h"

namespace glc {

// Header: case,backend,width,height,repeat,median_ms,min_ms,max_ms,max_diff_lsb,over_1lsb,
// psnr,renderer. A failed render has no numbers, so it has no row (the table shows it).
std::string bench_csv(const std::vector<BenchCase>& cases);

std::string bench_svg(const std::vector<BenchCase>& cases);

std::string bench_table(const std::vector<BenchCase>& cases);

}  // namespace glc
