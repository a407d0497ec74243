#include "harness/report/url_path.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

TEST_CASE("a link keeps unreserved characters and the slashes between segments") {
  CHECK(url_path("images/spot/edge_of-cone.v2~/reference.png") ==
        "images/spot/edge_of-cone.v2~/reference.png");
  CHECK(url_path("../cases/a/b.yaml") == "../cases/a/b.yaml");
  CHECK(url_path("/abs/x.png") == "/abs/x.png");
}

TEST_CASE("a link percent-encodes every other byte of a segment, as RFC 3986 says") {
  // '#' would start a fragment, '?' a query, '%41' would decode to 'A', ' ' ends the URL in
  // some readers; ':' in a first segment reads as a scheme; '&' and '"' matter to HTML.
  CHECK(url_path("images/a#b%41 c/x.png") == "images/a%23b%2541%20c/x.png");
  CHECK(url_path("q?x=1&y=\"2\"") == "q%3Fx%3D1%26y%3D%222%22");
  CHECK(url_path("c:d/e+f") == "c%3Ad/e%2Bf");
  // Non-ASCII as its UTF-8 bytes: "ü" is C3 BC.
  CHECK(url_path("\xC3\xBC/\x01\x7F\xFF") == "%C3%BC/%01%7F%FF");
  CHECK(url_path("") == "");
}

}  // namespace
}  // namespace glc
