// A file path as the pages of a report link to it (href, src): RFC 3986 percent-encoding of
// every path segment, so a case named "a#b%41 c" or "ü?" links to its own images instead of
// to a fragment, a query or another file. Every link a report page emits goes through it, and
// is HTML-escaped after it.
#pragma once

#include <string>
#include <string_view>

namespace glc {

// Keeps the unreserved characters (A-Z a-z 0-9 - . _ ~) and the '/' between segments; every
// other byte, UTF-8 bytes included, becomes %XX with upper-case hex digits.
std::string url_path(std::string_view path);

}  // namespace glc
