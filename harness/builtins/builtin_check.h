// The probe's verdict (docs/builtin-state.md): every member at every draw, as the GL read it
// back (builtin_readback.h), against the spec's value within its bound (builtin_expected.h).
// A mismatch that a recorded Mesa deviation (builtin_deviations.h) predicts is known; one it
// predicts that the GL does not show makes that record stale.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "harness/builtins/builtin_readback.h"
#include "scene/scene.h"

namespace glc {

struct BuiltinMismatch {
  int draw = 0;
  std::string member{};  // "gl_LightSource[0].halfVector"
  int compared = 4;      // components compared
  glm::dvec4 expected{0.0};
  BuiltinTexel got{};
  glm::dvec4 bound{0.0};
  std::int64_t ulps = 0;     // the largest distance in floats over the compared components
  std::string derivation{};  // from builtin_expected.h
  std::string deviation{};   // the recorded deviation's id when known, else empty

  std::string text() const;  // one line: member, draw, got, expected, bound, ulps
};

// One member over every draw.
struct BuiltinMemberStats {
  int checked = 0;
  int undefined = 0;
  int mismatches = 0;
  int known = 0;
  std::int64_t max_ulps = 0;
  // The largest |read - spec| / bound over its compared components where the member matched:
  // how much of its bound the GL used (0 when it gave the spec's float exactly).
  double max_bound_used = 0;
};

struct BuiltinCheck {
  int members = 0;  // members per draw
  int draws = 0;
  int checked = 0;    // member x draw pairs the spec derives a value for
  int undefined = 0;  // pairs it derives none for (a positional light's halfVector)
  int matched = 0;
  std::vector<BuiltinMismatch> mismatches{};  // unexplained ones
  std::vector<BuiltinMismatch> known{};       // predicted by a recorded deviation
  // Recorded deviations that predicted a mismatch at a draw where the GL gave the spec's value.
  std::vector<std::string> stale{};
  std::vector<BuiltinMemberStats> per_member{};  // in the order of builtin_members()
  std::string renderer{};
  // Set when the readback is not one row of every member per draw of the scene: nothing was
  // compared, and the check fails.
  std::string shape_error{};

  bool passed() const { return shape_error.empty() && mismatches.empty() && stale.empty(); }
};

BuiltinCheck check_builtin_state(const Scene& scene, const BuiltinReadback& readback);

// The distance between two floats in representable steps (0 for equal, including -0 and +0).
std::int64_t float_ulps(float a, float b);

}  // namespace glc
