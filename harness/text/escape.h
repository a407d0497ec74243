// Escaping for the formats the reports are written in.
#pragma once

#include <string>
#include <string_view>

namespace glc {

std::string json_string(std::string_view text);  // quoted, with JSON escapes
std::string xml_escape(std::string_view text);   // & < > " ' and control characters; HTML too

// Text safe to print on a terminal and to put in any report: valid UTF-8 is kept as it is;
// control characters and bytes that are not valid UTF-8 become C escapes ("\n", "\t", "\xBF"),
// so a case file's raw bytes never reach the screen.
std::string printable(std::string_view text);

}  // namespace glc
