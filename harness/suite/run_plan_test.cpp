// What a case is compared with before anything renders: the catalog's default comparisons with
// the coverage rules of the driver each reference models, the reference-only set of a
// reflection case, and `expect.require` turning comparisons into not-supported ones.
#include "harness/suite/run_plan.h"

#include <filesystem>
#include <fstream>

#include <catch2/catch.hpp>

#include "harness/backends/catalog.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

LoadedCase case_of(const std::string& name, const std::string& text) {
  const fs::path dir = fs::path(GLC_BINARY_DIR) / "test-output" / "run_plan_test";
  fs::create_directories(dir);
  const fs::path path = dir / (name + ".yaml");
  std::ofstream(path) << text;
  return load_case(path.string(), dir.string(), backend_vocabulary());
}

const char* const kLitSphere =
    "enable: [lighting]\nlights: [{index: 0}]\ndraws: [{mesh: {sphere: {}}}]\n";

std::string row(const PlannedComparison& p) {
  return p.expected.label() + " ~ " + p.actual.label() +
         (p.not_supported.empty() ? "" : " (" + p.not_supported + ")");
}

std::vector<std::string> rows(const std::vector<PlannedComparison>& plan) {
  std::vector<std::string> out;
  for (const PlannedComparison& p : plan) out.push_back(row(p));
  return out;
}

TEST_CASE("a case that states nothing compares every Mesa path with the reference modelling it") {
  CHECK(rows(plan_comparisons(case_of("default", kLitSphere), {})) ==
        std::vector<std::string>{
            "reference ~ osmesa", "reference ~ egl", "reference ~ glsl-gouraud",
            "reference[softpipe] ~ osmesa-softpipe", "reference-phong ~ glsl-phong",
            "reference-phong ~ glsl-phong-builtins"});
  // --backends keeps the comparisons whose backend under test is listed.
  CHECK(rows(plan_comparisons(case_of("default", kLitSphere), {"glsl-phong"})) ==
        std::vector<std::string>{"reference-phong ~ glsl-phong"});
}

TEST_CASE("a reflection case compares the float reference with the double one") {
  const std::string text = std::string(kLitSphere) + "specular_model: reflection\n";
  CHECK(rows(plan_comparisons(case_of("reflection", text), {})) ==
        std::vector<std::string>{"reference ~ reference-float",
                                 "reference-phong ~ reference-phong-float"});
}

TEST_CASE("expect.require makes a comparison with a backend that lacks it not supported") {
  const std::string text = std::string(kLitSphere) + "expect: {require: [glsl-120]}\n";
  CHECK(rows(plan_comparisons(case_of("require", text), {})) ==
        std::vector<std::string>{
            "reference ~ osmesa (osmesa lacks glsl-120, which the case requires)",
            "reference ~ egl (egl lacks glsl-120, which the case requires)",
            "reference ~ glsl-gouraud",
            "reference[softpipe] ~ osmesa-softpipe (osmesa-softpipe lacks glsl-120, which the "
            "case requires)",
            "reference-phong ~ glsl-phong", "reference-phong ~ glsl-phong-builtins"});
  const std::string two = std::string(kLitSphere) +
                          "expect: {require: [per-fragment-lighting], compare: [{expected: "
                          "reference-phong, actual: reference-phong-float}]}\n";
  CHECK(rows(plan_comparisons(case_of("require_two", two), {})) ==
        std::vector<std::string>{"reference-phong ~ reference-phong-float"});
}

}  // namespace
}  // namespace glc
