// UTF-8 as RFC 3629 defines it: no overlong forms, no surrogates, nothing above U+10FFFF.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>

namespace glc {

// The length of the well-formed sequence that starts at text[i], its code point set; 0 where
// the bytes there are not one.
std::size_t utf8_sequence_length(std::string_view text, std::size_t i, char32_t& code_point);

// Where the first byte is that does not start a well-formed sequence; nullopt for valid UTF-8.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

}  // namespace glc
