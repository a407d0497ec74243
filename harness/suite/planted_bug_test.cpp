// Why cases carry hand-derived probes: a mistake planted in the reference's lighting goes into
// goldens regenerated from it, and those goldens pass, since a golden is the reference's own
// output; the probes, derived from the spec by hand, catch it. Each planted mistake is made on
// the scene the reference lights (the same picture as a reference that computes it wrongly):
// the courses' reflection form (r . v)^s where GL uses the half vector (spec 2.14.1), and an
// attenuation that forgets its quadratic term.
#include <filesystem>
#include <functional>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"
#include "harness/case/case_files.h"
#include "harness/case/load_case.h"
#include "harness/compare/compare.h"
#include "harness/compare/probes.h"

namespace glc {
namespace {

struct PlantedBug {
  const char* name;
  std::function<void(Draw&)> plant;
};

const PlantedBug kBugs[] = {
    {"the reflection form where the half vector is due",
     [](Draw& d) { d.specular_model = SpecularModel::reflection; }},
    {"attenuation without its quadratic term",
     [](Draw& d) {
       for (Light& l : d.state.lights) l.quadratic_attenuation = 0;
     }},
};

std::vector<LoadedCase> probed_cases() {
  std::vector<LoadedCase> out;
  const std::string root = std::string(GLC_SOURCE_DIR) + "/cases";
  for (const std::string& file : discover_case_files({root})) {
    LoadedCase c = load_case(file, root, backend_vocabulary());
    if (!c.expect.probes.empty()) out.push_back(std::move(c));
  }
  return out;
}

Image render(const Scene& scene) {
  RenderResult r = make_backend("reference")->render(scene);
  REQUIRE(r.image);
  return *r.image;
}

// The probes that hold for the reference, which lights per vertex.
int failing_probes(const Image& image, const std::vector<PixelProbe>& probes) {
  int n = 0;
  for (const PixelProbe& p : probes)
    n += p.shading != ProbeShading::fragment && !check_probe(image, p).passed;
  return n;
}

TEST_CASE("a planted lighting mistake passes goldens regenerated from it, and fails the probes") {
  const std::vector<LoadedCase> cases = probed_cases();
  REQUIRE(cases.size() >= 100);
  for (const PlantedBug& bug : kBugs) {
    INFO("planted: " << bug.name);
    int cases_caught = 0, cases_changed = 0;
    for (const LoadedCase& c : cases) {
      Scene planted = c.scene;
      for (Draw& d : planted.draws) bug.plant(d);
      const Image wrong = render(planted);
      // A golden regenerated from the wrong reference is that image; it matches exactly.
      const Image golden = wrong;
      REQUIRE(compare(golden, wrong, {0, 0}).verdict == Verdict::pass);
      const Image right = render(c.scene);
      INFO(c.name);
      REQUIRE(failing_probes(right, c.expect.probes) == 0);  // the probes hold without the bug
      cases_changed += right.rgba8 != wrong.rgba8;
      cases_caught += failing_probes(wrong, c.expect.probes) > 0;
    }
    INFO(cases_changed << " of " << cases.size() << " probed cases change; the probes of "
                       << cases_caught << " fail");
    CHECK(cases_changed > 0);
    CHECK(cases_caught > 0);
  }
}

}  // namespace
}  // namespace glc
