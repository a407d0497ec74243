#include "harness/explore/oracle.h"

#include <algorithm>
#include <map>

#include "harness/backends/catalog.h"
#include "harness/backends/reference_backend.h"
#include "harness/builtins/builtin_check.h"
#include "harness/isolation/isolated_render.h"
#include "harness/isolation/render_info.h"
#include "harness/report/stats_text.h"

namespace glc {
namespace {

RenderResult render_one(const LoadedCase& loaded, const RenderVariant& v) {
  if (needs_isolation(v.backend)) return render_variant(loaded, v);
  try {
    const CoverageProfile profile = v.coverage_profile();
    std::unique_ptr<Backend> backend = make_backend(BackendRequest{v.backend, profile});
    if (!backend) throw std::runtime_error("unknown backend " + v.backend);
    return backend->render(loaded.scene);
  } catch (const std::exception& e) {
    RenderResult r;
    r.failure = RenderFailure{RenderFailure::Kind::other, v.label() + ": " + e.what()};
    return r;
  }
}

std::optional<Disagreement> judge_builtin(const LoadedCase& loaded, const CheckPair& pair) {
  const ReadbackOrFailure r = probe_builtin_state(loaded);
  Disagreement d;
  d.pair = pair;
  if (r.failure) {
    if (r.failure->kind == RenderFailure::Kind::not_supported) return std::nullopt;
    d.kind = std::string("builtin-state ") + failure_kind_text(r.failure->kind);
    d.summary = r.failure->message;
    return d;
  }
  const BuiltinCheck check = check_builtin_state(loaded.scene, *r.readback);
  if (!check.shape_error.empty()) {
    d.kind = "builtin-state shape";
    d.summary = check.shape_error;
  } else if (!check.mismatches.empty()) {
    d.kind = "builtin-state";
    d.summary = check.mismatches.front().text();
    d.failing = static_cast<long>(check.mismatches.size());
  } else if (!check.stale.empty()) {
    d.kind = "builtin-state stale";
    d.summary = "recorded deviation " + check.stale.front() + " did not reproduce";
  } else {
    return std::nullopt;
  }
  return d;
}

}  // namespace

std::optional<Disagreement> compare_images(const CheckPair& pair, const Image& expected,
                                           const Image& actual) {
  CompareResult result = compare(expected, actual, pair.tolerance);
  if (result.verdict == Verdict::pass || result.verdict == Verdict::warn) return std::nullopt;
  Disagreement d;
  d.pair = pair;
  if (result.verdict == Verdict::size_mismatch) {
    d.kind = "size mismatch";
    d.summary = "expected " + std::to_string(expected.width) + "x" +
                std::to_string(expected.height) + ", actual " + std::to_string(actual.width) + "x" +
                std::to_string(actual.height);
    return d;
  }
  d.kind = "image";
  d.summary = stats_text(result.stats, pair.tolerance);
  d.failing = result.stats.failing;
  // The largest failing (not excused) difference, first in scan order.
  int best = -1;
  for (int y = 0; y < result.height; ++y)
    for (int x = 0; x < result.width; ++x) {
      const std::size_t i = static_cast<std::size_t>(y) * result.width + x;
      if (!result.error_mask[i] || result.difference[i] <= best) continue;
      best = result.difference[i];
      d.worst.x = x;
      d.worst.y = y;
      d.worst.difference = best;
      for (int c = 0; c < 4; ++c) {
        d.worst.expected[c] = expected.rgba8[i * 4 + c];
        d.worst.actual[c] = actual.rgba8[i * 4 + c];
      }
    }
  d.has_pixel = best >= 0;
  d.expected_image = expected;
  d.actual_image = actual;
  d.comparison = std::move(result);
  return d;
}

std::vector<std::optional<Disagreement>> RenderingOracle::judge(
    const LoadedCase& loaded, const std::vector<CheckPair>& pairs) {
  std::map<RenderVariant, RenderResult> renders;
  const auto rendered = [&](const RenderVariant& v) -> const RenderResult& {
    auto it = renders.find(v);
    if (it == renders.end()) it = renders.emplace(v, render_one(loaded, v)).first;
    return it->second;
  };
  std::vector<std::optional<Disagreement>> out;
  for (const CheckPair& pair : pairs) {
    if (pair.builtin_state) {
      out.push_back(judge_builtin(loaded, pair));
      continue;
    }
    const RenderResult& e = rendered(pair.expected);
    const RenderResult& a = rendered(pair.actual);
    const bool unsupported = (e.failure && e.failure->kind == RenderFailure::Kind::not_supported) ||
                             (a.failure && a.failure->kind == RenderFailure::Kind::not_supported);
    if (unsupported) {
      out.emplace_back();
    } else if (e.failure || a.failure) {
      Disagreement d;
      d.pair = pair;
      const RenderResult& failed = e.failure ? e : a;
      d.kind = std::string(e.failure ? "expected " : "actual ") +
               failure_kind_text(failed.failure->kind);
      d.summary = failed.failure->message;
      out.push_back(std::move(d));
    } else {
      out.push_back(compare_images(pair, *e.image, *a.image));
    }
  }
  return out;
}

std::optional<Image> RenderingOracle::render_expected_with(const LoadedCase& loaded,
                                                           const CheckPair& pair,
                                                           const ModelledDeviations& deviations) {
  const RenderVariant& v = pair.expected;
  std::unique_ptr<Backend> reference =
      make_reference_backend(v.backend, v.coverage_profile(), {}, deviations);
  if (!reference) return std::nullopt;
  RenderResult r = reference->render(loaded.scene);
  if (r.failure || !r.image) return std::nullopt;
  return std::move(*r.image);
}

std::vector<std::string> RenderingOracle::shown_builtin_deviations(const LoadedCase& loaded) {
  const ReadbackOrFailure r = probe_builtin_state(loaded);
  if (r.failure) return {};
  const BuiltinCheck check = check_builtin_state(loaded.scene, *r.readback);
  if (!check.shape_error.empty() || !check.mismatches.empty()) return {};
  std::vector<std::string> ids;
  for (const BuiltinMismatch& m : check.known)
    if (std::find(ids.begin(), ids.end(), m.deviation) == ids.end()) ids.push_back(m.deviation);
  std::sort(ids.begin(), ids.end());  // one set, one signature, whatever the draw order
  return ids;
}

}  // namespace glc
