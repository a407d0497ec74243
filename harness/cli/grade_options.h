// The command line of `glconform grade` (docs/architecture.md "Command line").
#pragma once

#include "harness/cli/cli.h"
#include "harness/grade/grade_class.h"

namespace glc {

inline constexpr const char* kGradeUsage =
    "usage: glconform grade SUBMISSIONS --rubric RUBRIC.yaml --out DIR [-j N] [--timeout S] "
    "[--cases-root DIR] [--shard I/N]\n"
    "       glconform grade --submission DIR --rubric RUBRIC.yaml --results FILE [--timeout S] "
    "[--cases-root DIR]";

// Throws std::invalid_argument naming the option and what was expected.
GradeOptions parse_grade_options(const Args& args);

}  // namespace glc
