// The atomic writer is harness/image/atomic_file.h: image/ is the first folder that writes files,
// and PNGs must go through the same checked writer as the reports. This header keeps the files
// that include it by this path (cli/cmd_grade.cpp, cli/cmd_bench.cpp, bench/bench_cases.cpp)
// building until they name the writer's own header.
#pragma once

#include "harness/image/atomic_file.h"
