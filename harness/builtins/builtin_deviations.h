// Where Mesa's built-in uniforms are known to differ from the spec (docs/mesa-notes.md
// "Built-in uniforms"): one record per deviation, each with the state it happens in, the
// reason, the evidence and the smallest case that shows it. The probe reports a mismatch a
// record predicts as known, and a prediction the GL does not bear out as stale.
#pragma once

#include <cstddef>
#include <optional>
#include <string_view>
#include <vector>

#include "harness/builtins/builtin_expected.h"
#include "harness/builtins/builtin_members.h"
#include "scene/scene.h"

namespace glc {

struct BuiltinDeviation {
  std::string_view id{};
  std::string_view reason{};
  std::string_view evidence{};
  std::string_view case_file{};  // under cases/
  // Whether the deviation shows in `member` at draw `draw` of `scene`.
  bool (*applies)(const BuiltinMember& member, const Scene& scene, std::size_t draw) = nullptr;
  // True when `applies` is necessary but not sufficient: the GL shows the deviation in some of
  // those draws and the spec's value in the others, on state the scene does not hold (Mesa's
  // vertex buffering), so the spec's value there is no sign of a stale record.
  bool sometimes = false;
  // Where given, the value the GL reads when it shows the deviation: a mismatch that reads
  // anything else is not this deviation.
  std::optional<ExpectedMember> (*deviant)(const BuiltinMember& member, const Scene& scene,
                                           std::size_t draw) = nullptr;
};

// The records that predict a mismatch of `member` at that draw, in table order.
std::vector<const BuiltinDeviation*> predicted_deviations(const BuiltinMember& member,
                                                          const Scene& scene, std::size_t draw);

// Every record, for the documentation test.
const BuiltinDeviation* builtin_deviations_begin();
const BuiltinDeviation* builtin_deviations_end();

}  // namespace glc
