// Numbers typed on a command line: the whole text must be the number.
#pragma once

#include <optional>
#include <string_view>

namespace glc {

std::optional<long> whole_number(std::string_view text);     // "12" -> 12; "12x", "1.5" -> none
std::optional<double> finite_number(std::string_view text);  // "0.5", "1e3"; "nan", "inf" -> none

}  // namespace glc
