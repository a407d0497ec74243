#include "harness/explore/minimizer.h"

#include <filesystem>

#include <catch2/catch.hpp>

#include "harness/explore/check_pair.h"
#include "harness/explore/generator.h"
#include "harness/explore/planted_oracle_test.h"
#include "harness/explore/rng.h"
#include "harness/explore/scene_file.h"
#include "harness/explore/signature.h"

namespace glc {
namespace {

std::string scratch(const std::string& name) {
  const std::filesystem::path dir =
      std::filesystem::path(GLC_BINARY_DIR) / "test-output" / "explore-minimizer" / name;
  std::filesystem::create_directories(dir);
  return (dir / "scene.yaml").string();
}

// A generated scene with the planted bug added: light 5 with cutoff 0, flat shading, lighting.
CaseNode planted_scene(std::uint64_t seed) {
  CaseNode doc = generate_scene(seed).doc;
  doc.set("shade_model", CaseNode::word("flat"));
  CaseNode& enable = doc.set("enable", CaseNode::sequence(true));
  for (const char* e : {"lighting", "depth_test", "normalize", "color_material"})
    enable.push(CaseNode::word(e));
  CaseNode* lights = doc.find("lights");
  if (!lights) lights = &doc.set("lights", CaseNode::sequence());
  for (CaseNode& l : lights->items) l.erase("spot_cutoff");
  lights->items.erase(
      std::remove_if(lights->items.begin(), lights->items.end(),
                     [](const CaseNode& l) { return l.find("index")->text == "5"; }),
      lights->items.end());
  CaseNode spot = CaseNode::mapping();
  spot.set("index", CaseNode::integer(5));
  spot.set("diffuse", CaseNode::numbers({0.25, 0.5, 0.75, 1}));
  spot.set("position", CaseNode::numbers({0.123, 0.456, 2.5, 1}));
  spot.set("spot_cutoff", CaseNode::number(0));
  lights->push(spot);
  // Draws must not override the state the bug needs.
  for (CaseNode& d : doc.find("draws")->items)
    for (const char* key : {"shade_model", "enable", "lights"}) d.erase(key);
  return doc;
}

long count_vertices(const CaseNode& doc) {
  long n = 0;
  for (const CaseNode& d : doc.find("draws")->items)
    if (const CaseNode* v = d.find("vertices")) n += static_cast<long>(v->items.size());
  return n;
}

TEST_CASE("the minimizer keeps a planted disagreement while shrinking the scene to its cause") {
  test::PlantedOracle oracle;
  const std::string path = scratch("planted");
  for (const std::uint64_t seed : {scene_seed(3, 0), scene_seed(3, 1), scene_seed(3, 2)}) {
    const CaseNode start = planted_scene(seed);
    INFO(write_case_yaml(start));
    const LoadedCase loaded = write_and_load(start, path);
    const std::vector<CheckPair> pairs = plan_check_pairs(loaded, {"osmesa"});
    REQUIRE(pairs.size() == 1);
    REQUIRE(oracle.judge(loaded, pairs).front().has_value());
    const auto still_fails = [&](const CaseNode& doc) {
      try {
        return oracle.judge(write_and_load(doc, path), pairs).front().has_value();
      } catch (const CaseError&) {
        return false;
      }
    };
    const MinimizeResult m = minimize_case(start, still_fails);
    INFO(write_case_yaml(m.doc));
    // Still the same disagreement.
    CHECK(still_fails(m.doc));
    CHECK_FALSE(m.budget_spent);
    // Exactly the planted cause is left of the state.
    CHECK(state_keys(m.doc) ==
          std::set<std::string>{"enable=lighting", "lights.spot_cutoff=0", "shade_model=flat"});
    // Smaller everywhere: one draw, one light, the smallest image.
    CHECK(m.doc.find("draws")->items.size() == 1);
    CHECK(m.doc.find("lights")->items.size() == 1);
    CHECK(write_case_yaml(m.doc).size() < write_case_yaml(start).size() / 2);
    if (const CaseNode* v = m.doc.find("draws")->items[0].find("vertices"))
      CHECK(v->items.size() <= 4);  // the fewest its primitive takes
    CHECK(count_vertices(m.doc) <= count_vertices(start));
    CHECK(m.doc.find("size")->items[0].text == "4");
    // The numbers left are rounded.
    CHECK(write_case_yaml(m.doc).find("0.123") == std::string::npos);
    CHECK(m.tests > 0);
    CHECK(m.accepted > 0);
  }
}

TEST_CASE("the minimizer drops vertices in whole primitives") {
  CaseNode doc = read_case_tree(
      "size: [8, 8]\n"
      "draws:\n"
      "  - primitive: triangles\n"
      "    vertices:\n"
      "      - {position: [0, 0, 0]}\n      - {position: [1, 0, 0]}\n"
      "      - {position: [0, 1, 0]}\n      - {position: [0, 0, 0.5]}\n"
      "      - {position: [1, 0, 0.5]}\n      - {position: [0, 1, 0.5]}\n");
  // Fails while some vertex has z = 0.5.
  const auto still_fails = [](const CaseNode& d) {
    const CaseNode* draws = d.find("draws");
    if (!draws || draws->items.empty()) return false;
    const CaseNode* v = draws->items[0].find("vertices");
    if (!v || v->items.size() % 3 != 0) return false;
    for (const CaseNode& vertex : v->items)
      if (vertex.find("position")->items[2].text == "0.5") return true;
    return false;
  };
  const MinimizeResult m = minimize_case(doc, still_fails);
  CHECK(m.doc.find("draws")->items[0].find("vertices")->items.size() == 3);
  CHECK(still_fails(m.doc));
}

TEST_CASE("a budget of tests stops the minimizer with what it has") {
  CaseNode doc = planted_scene(scene_seed(4, 0));
  int calls = 0;
  MinimizeLimits limits;
  limits.max_tests = 5;
  const MinimizeResult m = minimize_case(
      doc, [&](const CaseNode&) { return ++calls > 0; }, limits);
  CHECK(calls == 5);
  CHECK(m.tests == 5);
  CHECK(m.budget_spent);
}

}  // namespace
}  // namespace glc
