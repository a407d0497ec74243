#include "harness/grade/grade_visibility.h"

#include <array>
#include <utility>

namespace glc {
namespace {

constexpr std::array<std::pair<Visibility, const char*>, 4> kNames = {{
    {Visibility::visible, "visible"},
    {Visibility::hidden, "hidden"},
    {Visibility::after_due_date, "after_due_date"},
    {Visibility::after_published, "after_published"},
}};

}  // namespace

const char* visibility_name(Visibility visibility) {
  for (const auto& [v, name] : kNames)
    if (v == visibility) return name;
  return "hidden";
}

const std::vector<std::string>& visibility_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& entry : kNames) out.push_back(entry.second);
    return out;
  }();
  return names;
}

std::optional<Visibility> parse_visibility(const std::string& name) {
  for (const auto& [v, n] : kNames)
    if (name == n) return v;
  return std::nullopt;
}

}  // namespace glc
