// cases/schema.json (what editors with a YAML language server validate and complete with) against
// the loader: the file is exactly what the loader's key table generates, every case under cases/
// passes both the loader and the schema, and the bad-input corpus is rejected by both except
// where an error needs more than a schema can say (listed below, and checked to be exactly those).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/json_schema.h"
#include "harness/case/load_case.h"
#include "harness/case/schema_check.h"

namespace fs = std::filesystem;

namespace {

const fs::path kRoot = GLC_SOURCE_DIR;
const fs::path kSchemaPath = kRoot / "cases" / "schema.json";

std::string read_text(const fs::path& p) {
  std::ostringstream s;
  s << std::ifstream(p).rdbuf();
  return s.str();
}

std::vector<fs::path> files_under(const fs::path& dir, const std::string& extension) {
  std::vector<fs::path> out;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    if (e.path().extension() == extension) out.push_back(e.path());
  std::sort(out.begin(), out.end());
  return out;
}

// Errors the loader finds that JSON Schema cannot express: YAML itself (syntax, duplicate keys,
// a second document), NaN and infinities (numbers to a schema validator), relations between
// values, what a backend can render, and the file's text (a Latin-1 byte, a raw control character).
const std::set<std::string> kUnparseable = {
    "yaml_unclosed_flow_list", "yaml_tab_indentation",  "yaml_bad_indentation", "second_document",
    "binary_garbage",          "limit_nesting_700",     "long_scalar_key",      "yaml_bad_alias",
    "yaml_tab_in_flow_indent", "yaml_unclosed_flow_map"};
const std::set<std::string> kBeyondSchema = {"duplicate_top_key",
                                             "duplicate_material_key",
                                             "light_listed_twice",
                                             "look_at_eye_is_center",
                                             "look_at_up_parallel",
                                             "ortho_left_equals_right",
                                             "rotate_zero_axis",
                                             "primitive_with_mesh",
                                             "reflection_compared_with_osmesa",
                                             "nan_diffuse",
                                             "infinite_position",
                                             "duplicate_key_in_flow_mapping",
                                             "latin1_description",
                                             "nan_vertex",
                                             "negative_inf_clear",
                                             "nul_byte",
                                             "ortho_near_equals_far",
                                             "perspective_far_equals_near",
                                             "utf8_continuation_alone",
                                             "utf8_overlong",
                                             "utf8_past_unicode",
                                             "utf8_surrogate",
                                             "utf8_truncated",
                                             "yaml_document_end_then_more",
                                             "yaml_duplicate_in_vertex"};

}  // namespace

TEST_CASE("cases/schema.json is exactly what the loader's key table generates") {
  const std::string generated = glc::case_json_schema(glc::backend_vocabulary());
  if (std::getenv("GLC_UPDATE_SCHEMA")) std::ofstream(kSchemaPath) << generated;
  INFO("regenerate: GLC_UPDATE_SCHEMA=1 build/tests/glc_integration_test \"cases/schema.json*\"");
  CHECK(read_text(kSchemaPath) == generated);
}

TEST_CASE("every case under cases/ passes the loader and the schema") {
  const YAML::Node schema = YAML::LoadFile(kSchemaPath.string());
  const std::vector<fs::path> cases = files_under(kRoot / "cases", ".yaml");
  REQUIRE_FALSE(cases.empty());
  for (const fs::path& path : cases) {
    INFO(path.string());
    CHECK_NOTHROW(
        glc::load_case(path.string(), (kRoot / "cases").string(), glc::backend_vocabulary()));
    CHECK(glc::schema_violation(YAML::LoadFile(path.string()), schema).value_or("") == "");
  }
}

TEST_CASE("the schema rejects every bad case whose mistake a schema can express") {
  const YAML::Node schema = YAML::LoadFile(kSchemaPath.string());
  int rejected = 0;
  for (const fs::path& path : files_under(kRoot / "tests" / "bad_cases", ".yaml")) {
    const std::string name = path.stem().string();
    if (kUnparseable.count(name)) continue;
    INFO(path.string());
    const bool schema_rejects =
        glc::schema_violation(YAML::LoadFile(path.string()), schema).has_value();
    // The work limits (cases/README.md "Limits") count what the whole case expands to, which a
    // schema cannot; the float range holds for every number, and the loader states it once
    // rather than the schema on each number. The schema may still reject such a case for
    // another of its mistakes.
    if (name.starts_with("limit_") || name.starts_with("float_overflow_")) continue;
    CHECK(schema_rejects == (kBeyondSchema.count(name) == 0));
    rejected += schema_rejects;
  }
  CHECK(rejected >= 50);
}

TEST_CASE("the schema checker itself fails what it should") {
  const YAML::Node schema = YAML::Load(R"({"type": "object", "properties": {
      "a": {"type": "integer", "minimum": 0, "maximum": 8},
      "b": {"enum": ["x", "y"]},
      "c": {"type": "array", "items": {"type": "number"}, "minItems": 2, "maxItems": 2}},
    "additionalProperties": false, "required": ["a"],
    "oneOf": [{"required": ["b"]}, {"required": ["c"]}]})");
  const auto violation = [&](const char* doc) {
    return glc::schema_violation(YAML::Load(doc), schema).value_or("valid");
  };
  CHECK(violation("{a: 3, b: x}") == "valid");
  CHECK(violation("{a: 3, c: [1, 2.5]}") == "valid");
  CHECK(violation("{a: 9, b: x}") == "/a: 9 violates maximum 8");
  CHECK(violation("{a: 1.5, b: x}") == "/a: expected integer, got number");
  CHECK(violation("{a: 1, b: z}") == "/b: 'z' is not in enum");
  CHECK(violation("{a: 1, c: [1]}") == "/c: fewer than 2 items");
  CHECK(violation("{a: 1, b: x, d: 0}") == ": additional property 'd'");
  CHECK(violation("{b: x}") == ": missing required 'a'");
  CHECK(violation("{a: 1, b: x, c: [1, 2]}") == ": not exactly one of oneOf");
  CHECK(glc::schema_violation(YAML::Load("5"), YAML::Load(R"({"format": "x"})")).value_or("") ==
        ": schema keyword 'format' is not understood by this checker");
}
