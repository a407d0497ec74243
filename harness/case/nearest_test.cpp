#include <catch2/catch.hpp>

#include "harness/case/nearest.h"

TEST_CASE("edit distance counts insertions, deletions and substitutions") {
  CHECK(glc::edit_distance("shinyness", "shininess") == 1);
  CHECK(glc::edit_distance("lightning", "lighting") == 1);
  CHECK(glc::edit_distance("", "abc") == 3);
  CHECK(glc::edit_distance("spot_cutof", "spot_cutoff") == 1);
  CHECK(glc::edit_distance("same", "same") == 0);
}

TEST_CASE("the nearest name is suggested only when it is a plausible typo") {
  const std::vector<std::string> keys = {"shininess", "specular", "spot_cutoff", "diffuse"};
  CHECK(glc::nearest_name("shinyness", keys) == "shininess");
  CHECK(glc::nearest_name("difuse", keys) == "diffuse");
  CHECK(glc::nearest_name("colour", keys) == std::nullopt);
  CHECK(glc::suggestion("difuse", keys) == " (did you mean 'diffuse'?)");
  CHECK(glc::suggestion("xyz", {"a", "b"}) == " (expected one of: a, b)");
}
