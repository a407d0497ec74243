#include "harness/explore/known_deviations.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "harness/backends/catalog.h"
#include "harness/case/case_files.h"
#include "harness/case/case_writer.h"
#include "harness/explore/geometry_rules.h"
#include "harness/explore/scene_file.h"

namespace glc {
namespace {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// A finding may need a few keys the record's case does without (front_face: cw where the case
// turns its quad around with a rotation instead).
constexpr std::size_t kMaxExtraKeys = 2;

// A record whose minimized case needs no more than lighting (a deviation that lives in the
// geometry, such as a denormal normal) would match every finding of its pair: it is not
// recognised by keys.
bool recognisable(const Signature& s) {
  std::size_t distinctive = 0;
  for (const std::string& k : s.keys) distinctive += k == "enable=lighting" ? 0 : 1;
  return distinctive >= 1 && s.keys.size() >= 2;
}

}  // namespace

KnownDeviations::KnownDeviations(const std::string& cases_dir, std::string scratch)
    : scratch_(std::move(scratch)) {
  if (cases_dir.empty() || !std::filesystem::is_directory(cases_dir)) return;
  for (const std::string& file : discover_case_files({cases_dir})) {
    try {
      const LoadedCase loaded = load_case(file, cases_dir, backend_vocabulary());
      for (const KnownDeviation& d : loaded.expect.known_deviations)
        records_.push_back({loaded.name, file, d.backend, d.reason, false, std::nullopt});
    } catch (const std::exception&) {
      // A suite case that does not load is the suite's problem, reported by `run`.
    }
  }
}

std::string KnownDeviations::recognise(const Signature& signature, Oracle& oracle,
                                       const MinimizeLimits& limits) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (KnownRecord& r : records_) {
    const ModellingReference model = modelling_reference(r.backend);
    const CatalogRow* row = find_backend(r.backend);
    CheckPair pair{
        modelling_variant(model.backend, r.backend), {r.backend, false}, Tolerance{}, false};
    if (!row || pair.label() != signature.pair) continue;
    if (!r.minimized) {
      r.minimized = true;
      try {
        CaseNode doc = read_case_tree(read_text(r.case_path));
        doc.erase("expect");
        doc.erase("description");
        doc.erase("tags");
        const std::string path = scratch_ + "/known.yaml";
        std::string kind;
        const auto fails = [&](const CaseNode& candidate) {
          try {
            const LoadedCase loaded = write_and_load(candidate, path);
            if (!loaded.warnings.empty() || !open_polygon_reason(loaded.scene).empty())
              return false;
            const auto v = oracle.judge(loaded, {pair});
            if (!v.front()) return false;
            if (kind.empty()) kind = v.front()->kind;
            return v.front()->kind == kind;
          } catch (const std::exception&) {
            return false;
          }
        };
        if (fails(doc)) {
          const MinimizeResult m = minimize_case(doc, fails, limits);
          r.signature = Signature{pair.label(), kind, state_keys(m.doc)};
        }
      } catch (const std::exception&) {
        r.signature.reset();
      }
    }
    if (!r.signature || r.signature->kind != signature.kind) continue;
    if (!recognisable(*r.signature)) continue;
    if (!std::includes(signature.keys.begin(), signature.keys.end(), r.signature->keys.begin(),
                       r.signature->keys.end()))
      continue;
    if (signature.keys.size() - r.signature->keys.size() > kMaxExtraKeys) continue;
    return r.case_name + " (" + r.backend + "): " + r.reason;
  }
  return {};
}

}  // namespace glc
