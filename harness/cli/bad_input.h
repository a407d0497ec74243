// Bad input, reported the one way every command reports it (docs/architecture.md "Command
// line"): a case's or a rubric's error alone, as FILE:LINE:COL: message, or "glconform COMMAND:
// problem" and the usage line for a bad option; then exit 2, before anything is written.
#pragma once

#include <functional>
#include <optional>
#include <string_view>
#include <vector>

#include "harness/case/load_case.h"

namespace glc {

inline constexpr int kBadInputExit = 2;

// Runs `prepare` (parse the options, load the cases). Returns kBadInputExit when it threw a
// CaseError or std::invalid_argument, having printed it; nullopt when it succeeded.
std::optional<int> bad_input_exit(std::string_view command, std::string_view usage,
                                  const std::function<void()>& prepare);

// The loader's warnings, one FILE:LINE:COL: warning: line each, on stderr.
void print_warnings(const std::vector<CaseWarning>& warnings);

}  // namespace glc
