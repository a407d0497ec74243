#include "scene/backend_names.h"

#include <catch2/catch.hpp>

using glc::parse_user_shader_name;

TEST_CASE("glsl:VERT,FRAG names a user's shader pair, one comma between two files") {
  const auto pair = parse_user_shader_name("glsl:a/phong.vert,a/phong.frag");
  REQUIRE(pair);
  CHECK(pair->vertex == "a/phong.vert");
  CHECK(pair->fragment == "a/phong.frag");
  CHECK(glc::user_shader_name(*pair) == "glsl:a/phong.vert,a/phong.frag");
  for (const char* bad : {"glsl:", "glsl:a.vert", "glsl:,b.frag", "glsl:a.vert,", "glsl:a,b,c",
                          "glsl-phong", "GLSL:a,b"}) {
    INFO(bad);
    CHECK_FALSE(parse_user_shader_name(bad));
  }
}

TEST_CASE("a vocabulary knows its names and which render the reflection model") {
  const glc::BackendVocabulary v{{"reference", "osmesa"}, {"reference"}, true, {}};
  CHECK(v.knows("osmesa"));
  CHECK(v.knows("glsl:a,b"));
  CHECK_FALSE(v.knows("osmesa2"));
  CHECK_FALSE(v.knows("glsl:a"));
  CHECK(v.renders_reflection("reference"));
  CHECK(v.renders_reflection("glsl:a,b"));
  CHECK_FALSE(v.renders_reflection("osmesa"));
}
