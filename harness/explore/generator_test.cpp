#include "harness/explore/generator.h"

#include <filesystem>
#include <set>

#include <catch2/catch.hpp>

#include "harness/case/load_case.h"
#include "harness/explore/rng.h"
#include "harness/explore/scene_file.h"

namespace glc {
namespace {

std::string scratch(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(GLC_BINARY_DIR) / "test-output" / "explore-generator" / name;
  std::filesystem::create_directories(dir);
  return (dir / "scene.yaml").string();
}

TEST_CASE("a seed gives the same scene every time") {
  CHECK(write_case_yaml(generate_scene(42).doc) == write_case_yaml(generate_scene(42).doc));
  CHECK(write_case_yaml(generate_scene(42).doc) != write_case_yaml(generate_scene(43).doc));
}

TEST_CASE("every generated scene loads with the real loader, without warnings") {
  const std::string path = scratch("load");
  for (std::uint64_t i = 0; i < 600; ++i) {
    const std::uint64_t seed = scene_seed(1, i);
    const GeneratedScene g = generate_scene(seed);
    INFO("scene seed " << seed << "\n" << write_case_yaml(g.doc));
    LoadedCase loaded;
    REQUIRE_NOTHROW(loaded = write_and_load(g.doc, path));
    for (const CaseWarning& w : loaded.warnings) FAIL_CHECK(w.to_string());
    CHECK(loaded.scene.width <= 64);
    CHECK(loaded.scene.height <= 64);
    CHECK(!loaded.scene.draws.empty());
  }
}

TEST_CASE("the scenes of a few thousand seeds reach every coverage item") {
  std::set<std::string> reached;
  for (std::uint64_t i = 0; i < 3000; ++i) {
    const GeneratedScene g = generate_scene(scene_seed(9, i));
    for (const std::string& item : g.coverage) {
      INFO(item);
      CHECK(std::find(coverage_items().begin(), coverage_items().end(), item) !=
            coverage_items().end());
      reached.insert(item);
    }
  }
  for (const std::string& item : coverage_items()) {
    INFO(item);
    CHECK(reached.count(item) == 1);
  }
}

}  // namespace
}  // namespace glc
