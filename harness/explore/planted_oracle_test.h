// A stand-in oracle for the explorer's tests: it "disagrees" on osmesa exactly when some draw
// has lighting on, flat shading and an enabled light with spot cutoff 0, the planted bug; it
// renders nothing, so the tests are fast and deterministic.
#pragma once

#include <atomic>

#include "harness/explore/oracle.h"

namespace glc::test {

inline bool has_planted_bug(const Scene& scene) {
  for (const Draw& d : scene.draws) {
    if (!d.state.enable.lighting || d.state.shade_model != ShadeModel::flat) continue;
    for (const Light& l : d.state.lights)
      if (l.enabled && l.spot_cutoff == 0) return true;
  }
  return false;
}

class PlantedOracle : public Oracle {
 public:
  std::vector<std::optional<Disagreement>> judge(const LoadedCase& loaded,
                                                 const std::vector<CheckPair>& pairs) override {
    ++calls;
    std::vector<std::optional<Disagreement>> out;
    for (const CheckPair& p : pairs) {
      if (p.actual.backend != "osmesa" || !has_planted_bug(loaded.scene)) {
        out.emplace_back();
        continue;
      }
      Disagreement d;
      d.pair = p;
      d.kind = "image";
      d.summary = "planted";
      d.has_pixel = true;
      d.worst.x = loaded.scene.width / 2;
      d.worst.y = loaded.scene.height / 2;
      d.failing = 1;
      out.push_back(d);
    }
    return out;
  }
  std::atomic<long> calls{0};
};

}  // namespace glc::test
