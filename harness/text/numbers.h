// Numbers typed on a command line: the whole text must be the number.
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace glc {

std::optional<long> whole_number(std::string_view text);     // "12" -> 12; "12x", "1.5" -> none
std::optional<double> finite_number(std::string_view text);  // "0.5", "1e3"; "nan", "inf" -> none

// A number for messages and generated files: as short as it reads ("120", "0.5", "1e+30"),
// ten significant digits at most.
std::string format_number(double v);

}  // namespace glc
