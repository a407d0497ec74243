// The cases `glconform bench` sweeps when none are named: one lit sphere each for 1 light,
// 8 lights (docs/mesa-notes.md's speed table: 8 lights, sphere 32x16) and a Phong highlight, and a
// tessellated plane under a spotlight with all three attenuation factors, so the cost of each
// feature the reference specialises on (features.h) shows in the sweep.
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace glc {

struct BuiltinBenchCase {
  std::string_view name;  // "bench/one_light"; the file is ROOT/NAME.yaml
  std::string_view yaml;
};

const std::vector<BuiltinBenchCase>& builtin_bench_cases();

// Writes every built-in case under `root` (which becomes the cases root, so the names above
// are the case names) and returns the file paths, so that the timing children and a later
// `glconform bench ROOT` load exactly what was measured. Throws std::runtime_error.
std::vector<std::string> write_builtin_bench_cases(const std::string& root);

}  // namespace glc
