// Escaping for the formats the reports are written in.
#pragma once

#include <string>
#include <string_view>

namespace glc {

std::string json_string(std::string_view text);  // quoted, with JSON escapes
std::string xml_escape(std::string_view text);   // & < > " ' and control characters; HTML too

}  // namespace glc
