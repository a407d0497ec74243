#include "harness/report/case_info.h"

#include "harness/report/feature_labels.h"

namespace glc {

CaseInfo case_info_of(const LoadedCase& c) {
  return {c.name,
          c.path,
          c.description,
          c.tags,
          feature_labels(c.scene.features()),
          static_cast<int>(c.expect.probes.size())};
}

}  // namespace glc
