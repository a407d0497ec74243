#include "harness/explore/explore.h"

#include <filesystem>
#include <set>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/explore/explore_report.h"
#include "harness/explore/generator.h"
#include "harness/explore/geometry_rules.h"
#include "harness/explore/planted_oracle_test.h"
#include "harness/explore/rng.h"
#include "harness/explore/scene_file.h"
#include "harness/explore/signature.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

fs::path fresh(const std::string& name) {
  const fs::path dir = fs::path(GLC_BINARY_DIR) / "test-output" / "explore" / name;
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

TEST_CASE("explore groups every hit of a planted bug under one signature") {
  const fs::path dir = fresh("planted");
  ExploreOptions options;
  options.seed = 11;
  options.max_scenes = 150;
  options.jobs = 1;
  options.backends = {"osmesa"};
  options.known_cases = "";
  options.out_dir = dir.string();
  test::PlantedOracle oracle;
  ExploreResult result = explore(options, oracle, nullptr);

  // How many of those scenes carry the bug, judged without the explorer.
  long planted = 0, open = 0;
  for (std::uint64_t i = 0; i < 150; ++i) {
    const LoadedCase c = write_and_load(explore_scene(11, i), (dir / "check.yaml").string());
    if (!open_polygon_reason(c.scene).empty()) {
      ++open;  // not judged: the spec leaves a non-convex polygon open
      continue;
    }
    planted += test::has_planted_bug(c.scene) ? 1 : 0;
  }
  REQUIRE(planted > 0);
  CHECK(result.stats.scenes == 150);
  CHECK(result.stats.invalid_scenes == 0);
  CHECK(result.stats.open_scenes == open);
  CHECK(open < 15);
  // One pair per judged scene: osmesa; no GLSL backend, so no built-in state probe.
  CHECK(result.stats.comparisons == 150 - open);
  CHECK(result.stats.hits == planted);
  REQUIRE(result.findings.size() == 1);
  const Finding& f = result.findings.front();
  CHECK(f.hits == planted);
  CHECK(f.signature.pair == "reference vs osmesa");
  CHECK(f.signature.keys ==
        std::set<std::string>{"enable=lighting", "lights.spot_cutoff=0", "shade_model=flat"});

  const std::string report = write_explore_report(result, options);
  CHECK(fs::exists(report));
  REQUIRE(!f.file.empty());
  const fs::path finding = dir / result.findings.front().file;
  CHECK(fs::exists(finding));
  // The finding is an ordinary case: it loads, and the planted bug is still in it.
  const LoadedCase loaded =
      load_case(finding.string(), (dir / "findings").string(), backend_vocabulary());
  CHECK(test::has_planted_bug(loaded.scene));
  CHECK(loaded.description.find("reference vs osmesa") != std::string::npos);
}

// Disagrees on glsl-phong-builtins in every scene, and on glsl-phong in scenes with lighting
// when `twin_disagrees`; its probe "shows" one recorded built-in deviation.
class BuiltinsOracle : public Oracle {
 public:
  explicit BuiltinsOracle(bool twin_disagrees) : twin_disagrees_(twin_disagrees) {}
  std::vector<std::optional<Disagreement>> judge(const LoadedCase&,
                                                 const std::vector<CheckPair>& pairs) override {
    std::vector<std::optional<Disagreement>> out;
    for (const CheckPair& p : pairs) {
      const bool hit = p.actual.backend == "glsl-phong-builtins" ||
                       (twin_disagrees_ && p.actual.backend == "glsl-phong");
      if (!hit) {
        out.emplace_back();
        continue;
      }
      Disagreement d;
      d.pair = p;
      d.kind = "image";
      out.push_back(d);
    }
    return out;
  }
  std::vector<std::string> shown_builtin_deviations(const LoadedCase&) override {
    return {"mesa-half-vector-default-position"};
  }

 private:
  bool twin_disagrees_;
};

TEST_CASE("a derived built-ins backend's hit is the probe's deviation when its twin agrees") {
  for (const bool twin_disagrees : {false, true}) {
    const fs::path dir = fresh(twin_disagrees ? "builtins-twin" : "builtins");
    ExploreOptions options;
    options.seed = 3;
    options.max_scenes = 6;
    options.backends = {"glsl-phong", "glsl-phong-builtins"};
    options.known_cases = "";
    options.out_dir = dir.string();
    options.minimize.max_tests = 5;
    BuiltinsOracle oracle(twin_disagrees);
    const ExploreResult result = explore(options, oracle, nullptr);
    bool explained = false;
    for (const Finding& f : result.findings)
      explained |=
          f.signature.keys == std::set<std::string>{"builtin=mesa-half-vector-default-position"};
    // With the twin disagreeing too, the difference may be the program's: not explained.
    CHECK(explained == !twin_disagrees);
    CHECK((result.stats.explained_hits > 0) == !twin_disagrees);
  }
}

TEST_CASE("two runs with one seed judge the same scenes") {
  CHECK(write_case_yaml(explore_scene(5, 3)) == write_case_yaml(explore_scene(5, 3)));
  CHECK(write_case_yaml(explore_scene(5, 3)) != write_case_yaml(explore_scene(6, 3)));
}

TEST_CASE("a finding's header says what differs, where and what it needs") {
  Finding f;
  f.signature = {"reference vs osmesa", "image", {"enable=lighting", "shade_model=flat"}};
  f.disagreement.pair.expected.backend = "reference";
  f.disagreement.pair.actual.backend = "osmesa";
  f.disagreement.kind = "image";
  f.disagreement.summary = "max difference 200 LSB";
  f.disagreement.has_pixel = true;
  f.disagreement.worst.x = 3;
  f.disagreement.worst.y = 2;
  f.disagreement.worst.expected = {201, 201, 201, 255};
  f.disagreement.worst.actual = {10, 10, 10, 255};
  f.disagreement.failing = 7;
  f.hits = 4;
  f.scene_indices = {2, 9};
  ExploreOptions options;
  options.seed = 77;
  const std::string h = finding_header(f, options);
  CHECK(h.find("--seed 77") != std::string::npos);
  CHECK(h.find("What differs: reference vs osmesa, image") != std::string::npos);
  CHECK(h.find("window pixel (3, 2)") != std::string::npos);
  CHECK(h.find("expected (201, 201, 201, 255)") != std::string::npos);
  CHECK(h.find("actual (10, 10, 10, 255)") != std::string::npos);
  CHECK(h.find("Needs: enable=lighting, shade_model=flat") != std::string::npos);
}

TEST_CASE("one disagreement seen through several submit paths is one family") {
  const std::set<std::string> keys = {"enable=lighting", "lights.position"};
  const Signature immediate{"reference vs osmesa", "image", keys};
  const Signature vbo{"reference vs osmesa@vbo", "image", keys};
  const Signature softpipe{"reference[softpipe] vs osmesa-softpipe@display_list", "image", keys};
  CHECK(family_of(vbo) == immediate);
  CHECK(family_of(Signature{"reference[quads v1-v3] vs osmesa@vbo", "image", keys}) == immediate);
  CHECK(family_of(immediate) == immediate);
  CHECK(family_of(softpipe).pair == "reference[softpipe] vs osmesa-softpipe");
  CHECK(family_of(Signature{"reference vs osmesa@vbo", "image", {"enable=lighting"}}) != immediate);
  CHECK(family_of(Signature{"reference vs egl@arrays", "image", keys}) != immediate);
  std::vector<Finding> findings(3);
  findings[0].signature = immediate;
  findings[1].signature = vbo;
  findings[2].signature = softpipe;
  CHECK(family_count(findings) == 2);
}

}  // namespace
}  // namespace glc
