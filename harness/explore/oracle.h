// What judges a scene: the renders and the comparer (RenderingOracle), or a stand-in in tests.
// The minimizer and the explorer see only this interface, so a planted disagreement can be
// shrunk deterministically without a GL.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "harness/explore/check_pair.h"
#include "reference_impl/modelled_deviations.h"

namespace glc {

class Oracle {
 public:
  virtual ~Oracle() = default;
  // One verdict per pair, in order: nullopt where the pair agrees (or cannot be judged: a
  // backend that does not support the scene).
  virtual std::vector<std::optional<Disagreement>> judge(const LoadedCase& loaded,
                                                         const std::vector<CheckPair>& pairs) = 0;
  // The pair's expected side, a reference variant, rendered with `deviations`
  // (deviation_models.h); nullopt when this oracle cannot (the default) or the render failed.
  virtual std::optional<Image> render_expected_with(const LoadedCase&, const CheckPair&,
                                                    const ModelledDeviations&) {
    return std::nullopt;
  }
  // The recorded built-in deviations (harness/builtins/builtin_deviations.h) the built-in state
  // probe shows in this scene, when it shows no unexplained mismatch; empty otherwise, and from
  // this default.
  virtual std::vector<std::string> shown_builtin_deviations(const LoadedCase&) { return {}; }
};

// The real one. Each variant renders once per call and is shared by the pairs that use it.
// Mesa and GLSL backends render in a worker process (render_case.h, as `glconform run` does);
// the CPU reference renders in this process, since every scene explore makes or shrinks is
// small (at most 64 x 64 pixels and a few hundred vertices). The comparer's rules are the
// suite's: edge and undefined masks, the pair's tolerance.
class RenderingOracle : public Oracle {
 public:
  std::vector<std::optional<Disagreement>> judge(const LoadedCase& loaded,
                                                 const std::vector<CheckPair>& pairs) override;
  std::optional<Image> render_expected_with(const LoadedCase& loaded, const CheckPair& pair,
                                            const ModelledDeviations& deviations) override;
  std::vector<std::string> shown_builtin_deviations(const LoadedCase& loaded) override;
};

// The comparer's verdict on two images as a disagreement, or nullopt when they agree.
std::optional<Disagreement> compare_images(const CheckPair& pair, const Image& expected,
                                           const Image& actual);

}  // namespace glc
