#include "harness/cli/bad_input.h"

#include <cstdio>
#include <stdexcept>
#include <string>

namespace glc {

std::optional<int> bad_input_exit(std::string_view command, std::string_view usage,
                                  const std::function<void()>& prepare) {
  try {
    prepare();
    return std::nullopt;
  } catch (const CaseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "glconform %.*s: %s\n%.*s\n", static_cast<int>(command.size()),
                 command.data(), e.what(), static_cast<int>(usage.size()), usage.data());
  }
  return kBadInputExit;
}

void print_warnings(const std::vector<CaseWarning>& warnings) {
  for (const CaseWarning& w : warnings) std::fprintf(stderr, "%s\n", w.to_string().c_str());
}

}  // namespace glc
