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

TEST_CASE("BACKEND@PATH names a submit path; the plain name is immediate mode") {
  using glc::SubmitName;
  using glc::SubmitPath;
  CHECK(glc::parse_submit_name("osmesa") == SubmitName{"osmesa", SubmitPath::immediate});
  CHECK(glc::parse_submit_name("osmesa@arrays") == SubmitName{"osmesa", SubmitPath::arrays});
  CHECK(glc::parse_submit_name("osmesa-softpipe@vbo") ==
        SubmitName{"osmesa-softpipe", SubmitPath::vbo});
  CHECK(glc::parse_submit_name("egl@display_list") == SubmitName{"egl", SubmitPath::display_list});
  for (const glc::SubmitPathInfo& info : glc::kSubmitPaths) {
    INFO(info.name);
    const std::string name = glc::submit_name({"egl", info.path});
    CHECK(glc::parse_submit_name(name) == SubmitName{"egl", info.path});
    CHECK(glc::submit_path_name(info.path) == info.name);
  }
  CHECK(glc::submit_name({"osmesa", SubmitPath::immediate}) == "osmesa");
  for (const char* bad : {"osmesa@", "@vbo", "osmesa@immediate", "osmesa@VBO", "osmesa@vbo@vbo",
                          "osmesa@display-list", "", "glsl:a@b.vert,c.frag"}) {
    INFO(bad);
    CHECK_FALSE(glc::parse_submit_name(bad));
  }
}

TEST_CASE("a malformed BACKEND@PATH says what is wrong") {
  CHECK(glc::submit_name_problem("osmesa") == "");
  CHECK(glc::submit_name_problem("osmesa@vbo") == "");
  CHECK(glc::submit_name_problem("osmesa@immediate") ==
        "'osmesa@immediate': immediate mode is the plain name 'osmesa'");
  CHECK(glc::submit_name_problem("osmesa@strips") ==
        "'osmesa@strips': unknown submit path 'strips' (known: arrays, vbo, display_list; the "
        "plain name 'osmesa' is immediate mode)");
  CHECK(glc::submit_name_problem("@vbo") == "'@vbo' names no backend before '@'");
  CHECK(glc::submit_name_problem("egl@vbo@arrays") == "'egl@vbo@arrays' has more than one '@'");
}
