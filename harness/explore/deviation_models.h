// The Mesa deviations the reference can model (reference_impl/modelled_deviations.h), one row
// each: the name explore reports, the recorded case whose known deviations give the evidence,
// and the flags. A disagreement of a fixed-function Mesa backend is explained by a set of them
// when the reference with those deviations agrees with the backend by the comparer's own rules
// (docs/explore.md "Explained by a modelled deviation"): then every pixel of the difference is
// accounted for, whatever state keys the scene holds.
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "harness/explore/oracle.h"
#include "reference_impl/modelled_deviations.h"

namespace glc {

struct DeviationModel {
  std::string_view name{};                  // "zero-shininess-lit"
  std::vector<std::string_view> records{};  // the cases that record it, "extremes/shininess_0_spot"
  ModelledDeviations deviations{};
};

const std::vector<DeviationModel>& deviation_models();

// The fewest models (in table order) whose reference agrees with d's actual image, or none when
// no set of them does, or d is not an image disagreement of a fixed-function Mesa backend. Each
// try is one in-process reference render: every model together, then each smaller set (larger
// first), on every draw. Through glBegin/glEnd, zero-shininess-lit (with every model, and alone)
// is then tried on each other subset of a scene's draws (up to 5 draws; of more, the first k),
// most draws first (modelled_deviations.h: which draws show it there depends on Mesa's vertex
// buffering); `draws`, when given, gets the mask that agreed.
std::vector<const DeviationModel*> explaining_models(Oracle& oracle, const LoadedCase& loaded,
                                                     const Disagreement& d,
                                                     unsigned long long* draws);
inline std::vector<const DeviationModel*> explaining_models(Oracle& oracle,
                                                            const LoadedCase& loaded,
                                                            const Disagreement& d) {
  return explaining_models(oracle, loaded, d, nullptr);
}

// The reference's flags for `models` (on every draw).
ModelledDeviations deviations_for(const std::vector<const DeviationModel*>& models);

// Whether `case_name` records a modelled deviation. Such a record is recognised only by its
// model (a whole-image agreement), never by the state keys a finding shares with it.
bool records_a_model(std::string_view case_name);

// "zero-shininess-lit + strict-spot-cone".
std::string model_names(const std::vector<const DeviationModel*>& models);

}  // namespace glc
