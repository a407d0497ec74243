// What the specification says each built-in member holds at a draw (docs/builtin-state.md),
// computed in double from the float values the replay gave the GL, with the largest error a
// float implementation may add: the bound the probe's comparison allows, per member.
#pragma once

#include <string>

#include <glm/glm.hpp>

#include "harness/builtins/builtin_members.h"
#include "scene/scene.h"

namespace glc {

struct ExpectedMember {
  // False where the spec derives no value for the member at this draw (a positional light's
  // halfVector, the inverse of a singular matrix); `derivation` then says why.
  bool defined = true;
  glm::dvec4 value{0.0};
  // Per component: the largest |read - value| allowed. 0 for a value the GL only stores,
  // which must come back bit for bit; a multiple of u = 2^-24 times the magnitudes of the
  // terms for a derived one (docs/builtin-state.md "Bounds").
  glm::dvec4 bound{0.0};
  int compared = 4;          // the leading components the spec defines (3 for sceneColor's rgb)
  bool direction = false;    // compared as a unit vector: both sides normalized first
  std::string derivation{};  // the spec section and formula, e.g. "GL 2.1 2.14.1: M_s P"
};

ExpectedMember expected_member(const BuiltinMember& member, const Draw& draw);

}  // namespace glc
