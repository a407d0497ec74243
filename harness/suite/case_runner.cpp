#include "harness/suite/case_runner.h"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <set>

#include "harness/backends/catalog.h"
#include "harness/builtins/builtin_check.h"
#include "harness/builtins/builtin_deviations.h"
#include "harness/builtins/builtin_members.h"
#include "harness/compare/heatmap.h"
#include "harness/compare/probes.h"
#include "harness/image/png_io.h"
#include "harness/isolation/render_case.h"
#include "harness/isolation/render_info.h"
#include "harness/report/feature_labels.h"
#include "harness/report/stats_text.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

struct Rendered {
  RenderResult result;
  RenderInfo info;
};

// A file name for a variant: user shader names (glsl:VERT,FRAG) carry path characters;
// "reference.softpipe", "reference.quads-v1-v3" for the reference under another driver's rules.
std::string file_stem(const RenderVariant& v) {
  std::string stem = v.softpipe_coverage ? v.backend + ".softpipe" : v.backend;
  if (v.smooth_quad_diagonal)
    stem += *v.smooth_quad_diagonal == QuadDiagonal::v0_v2 ? ".quads-v0-v2" : ".quads-v1-v3";
  for (char& c : stem)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '-' && c != '.' && c != '_') c = '_';
  return stem;
}

Status failure_status(RenderFailure::Kind k) {
  switch (k) {
    case RenderFailure::Kind::not_supported:
      return Status::not_supported;
    case RenderFailure::Kind::crash:
      return Status::crash;
    case RenderFailure::Kind::timeout:
      return Status::timeout;
    default:
      return Status::fail;
  }
}

// Writes one image of the report, or lists it as not written; returns whether it was written.
template <typename Write>
bool save_image(const fs::path& path, Write write, std::vector<UnwrittenFile>& unwritten) {
  try {
    write(path.string());
    return true;
  } catch (const std::exception& e) {
    unwritten.push_back({path.string(), e.what()});
    return false;
  }
}

Rendered render_and_save(const LoadedCase& c, const RenderVariant& v, const fs::path& out_dir,
                         std::vector<UnwrittenFile>& unwritten) {
  Rendered r{render_variant(c, v), {}};
  r.info = {v.label(), r.result.renderer, r.result.version, r.result.seconds, {}, {}};
  if (r.result.failure) {
    r.info.failure =
        std::string(failure_kind_text(r.result.failure->kind)) + ": " + r.result.failure->message;
    return r;
  }
  const fs::path rel = fs::path("images") / c.name / (file_stem(v) + ".png");
  const auto write = [&](const std::string& path) { write_png(path, *r.result.image); };
  if (save_image(out_dir / rel, write, unwritten))
    r.info.image = rel.generic_string();
  else
    r.info.failure = unwritten.back().error;  // "PATH: not written: ..."
  return r;
}

// A failed render decides the status; the worse side wins when both failed.
void judge_failed_render(ComparisonRecord& rec, const Rendered& e, const Rendered& a) {
  for (const Rendered* side : {&e, &a}) {
    if (!side->result.failure) continue;
    const Status s = failure_status(side->result.failure->kind);
    if (rec.message.empty() || severity(s) > severity(rec.status)) rec.status = s;
    rec.message +=
        (rec.message.empty() ? "" : "; ") + side->info.variant + " " + side->info.failure;
  }
}

void write_comparison_images(ComparisonRecord& rec, const PlannedComparison& p,
                             const Image& expected, const CompareResult& result,
                             const fs::path& out_dir, const std::string& case_name,
                             std::vector<UnwrittenFile>& unwritten) {
  const std::string stem = file_stem(p.expected) + "--" + file_stem(p.actual);
  const fs::path heat = fs::path("images") / case_name / (stem + ".heat.png");
  const fs::path mask = fs::path("images") / case_name / (stem + ".mask.png");
  const auto write_heat = [&](const std::string& path) {
    write_png(path, heatmap(expected, result));
  };
  const auto write_mask = [&](const std::string& path) {
    write_mask_png(path, result.width, result.height, result.error_mask);
  };
  if (save_image(out_dir / heat, write_heat, unwritten))
    rec.heatmap = heat.generic_string();
  else
    rec.message += "; " + unwritten.back().error;
  if (save_image(out_dir / mask, write_mask, unwritten))
    rec.error_mask = mask.generic_string();
  else
    rec.message += "; " + unwritten.back().error;
}

// Whether a variant's backend lights per fragment (the catalog's per-fragment-lighting).
bool lights_per_fragment(const std::string& variant) {
  const std::string backend = variant.substr(0, variant.find('['));
  const CatalogRow* row = find_backend(backend);
  return row && std::find(row->capabilities.begin(), row->capabilities.end(),
                          "per-fragment-lighting") != row->capabilities.end();
}

// The case's hand-derived probes on each side that has an image (those whose shading applies). A
// failing probe makes the comparison a probe-fail whatever the images' agreement: a golden or an
// agreeing backend never hides a pixel the spec fixes. Returns whether only the actual side failed
// one.
bool judge_probes(ComparisonRecord& rec, const std::vector<PixelProbe>& probes, const Rendered& e,
                  const Rendered& a) {
  std::string first_failure;
  bool expected_side_failed = false;
  int failed = 0;
  for (const Rendered* side : {&e, &a}) {
    if (side->result.failure || !side->result.image) continue;
    const bool per_fragment = lights_per_fragment(side->info.variant);
    for (const PixelProbe& p : probes) {
      if (p.shading == (per_fragment ? ProbeShading::vertex : ProbeShading::fragment)) continue;
      ProbeRecord r{side->info.variant, p, check_probe(*side->result.image, p)};
      if (!r.outcome.passed) {
        if (failed++ == 0) first_failure = r.text();
        expected_side_failed = expected_side_failed || side == &e;
      }
      rec.probes.push_back(std::move(r));
    }
  }
  if (failed == 0) return false;
  if (rec.status == Status::pass || rec.status == Status::fail) rec.status = Status::probe_fail;
  const std::string more =
      failed > 1 ? " (and " + std::to_string(failed - 1) + " more failing probes)" : "";
  rec.message = first_failure + more + (rec.message.empty() ? "" : "; " + rec.message);
  return !expected_side_failed;
}

// Known deviations turn a failure into expected-fail and a pass into unexpected-pass. A probe
// failing on the expected side (the reference) is never excused by the actual side's deviation.
void apply_deviation(ComparisonRecord& rec, bool probes_fail_on_actual_only) {
  if (rec.deviation_reason.empty()) return;
  if (rec.status == Status::probe_fail && probes_fail_on_actual_only) {
    rec.status = Status::expected_fail;
  } else if (rec.status == Status::fail) {
    rec.status = Status::expected_fail;  // the reason travels in deviation_reason, shown apart
  } else if (rec.status == Status::pass) {
    rec.status = Status::unexpected_pass;
    rec.message = "known deviation no longer reproduces (" + rec.deviation_reason +
                  "); remove it from the case; " + rec.message;
  }
}

// The clear colour as the 8-bit value every backend stores (clamp, then round(c * 255)).
std::array<std::uint8_t, 4> clear_rgba8(const Scene& scene) {
  std::array<std::uint8_t, 4> out{};
  for (int c = 0; c < 4; ++c)
    out[c] = static_cast<std::uint8_t>(
        std::nearbyint(std::clamp(scene.clear_color[c], 0.0, 1.0) * 255.0));
  return out;
}

void judge_images(ComparisonRecord& rec, const PlannedComparison& p, const Image& expected,
                  const Image& actual, const fs::path& out_dir, const LoadedCase& loaded,
                  std::vector<UnwrittenFile>& unwritten) {
  const std::string& case_name = loaded.name;
  const auto start = std::chrono::steady_clock::now();
  const CompareResult result = compare(expected, actual, p.tolerance);
  rec.compare_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (result.verdict == Verdict::size_mismatch) {
    rec.status = Status::fail;
    rec.message = "size mismatch: expected " + std::to_string(expected.width) + "x" +
                  std::to_string(expected.height) + ", actual " + std::to_string(actual.width) +
                  "x" + std::to_string(actual.height);
    return;
  }
  rec.compared = true;
  rec.stats = result.stats;
  rec.stats.coverage_mismatch =
      count_coverage_mismatch(expected, actual, clear_rgba8(loaded.scene));
  rec.status = result.verdict == Verdict::fail ? Status::fail : Status::pass;
  rec.message = stats_text(result.stats, p.tolerance);
  write_comparison_images(rec, p, expected, result, out_dir, case_name, unwritten);
}

ComparisonRecord judge(const PlannedCase& planned, const PlannedComparison& p,
                       const std::map<RenderVariant, Rendered>& renders, const fs::path& out_dir,
                       std::vector<UnwrittenFile>& unwritten) {
  ComparisonRecord rec;
  rec.case_info = case_info_of(planned.loaded);
  rec.tolerance = p.tolerance;
  if (p.deviation) {
    rec.deviation_reason = p.deviation->reason;
    rec.deviation_evidence = p.deviation->evidence;
  }
  if (!p.not_supported.empty()) {
    rec.expected.variant = p.expected.label();
    rec.actual.variant = p.actual.label();
    rec.status = Status::not_supported;
    rec.message = p.not_supported;
    return rec;
  }
  const Rendered& e = renders.at(p.expected);
  const Rendered& a = renders.at(p.actual);
  rec.expected = e.info;
  rec.actual = a.info;
  if (e.result.failure || a.result.failure)
    judge_failed_render(rec, e, a);
  else
    judge_images(rec, p, *e.result.image, *a.result.image, out_dir, planned.loaded, unwritten);
  const bool actual_only = judge_probes(rec, planned.loaded.expect.probes, e, a);
  apply_deviation(rec, actual_only);
  return rec;
}

BuiltinStateRecord builtin_state_record(const BuiltinCheck& check) {
  BuiltinStateRecord b;
  b.members = check.members;
  b.draws = check.draws;
  b.checked = check.checked;
  b.matched = check.matched;
  b.undefined = check.undefined;
  for (const BuiltinMismatch& m : check.mismatches) b.mismatches.push_back(m.text());
  for (const BuiltinMismatch& m : check.known) b.known.push_back(m.text());
  b.stale = check.stale;
  const std::vector<BuiltinMember>& members = builtin_members();
  for (std::size_t i = 0; i < check.per_member.size() && i < members.size(); ++i) {
    const BuiltinMemberStats& s = check.per_member[i];
    b.per_member.push_back({members[i].name, s.checked, s.undefined, s.mismatches, s.known,
                            s.max_ulps, s.max_bound_used});
  }
  return b;
}

// The built-in state probe as one more record of the case: the spec's values (expected)
// against what the GL's built-in uniforms held (actual), docs/builtin-state.md. An unexplained
// mismatch fails it, a recorded deviation alone makes it expected-fail, and a recorded
// deviation the GL did not show makes it an unexpected pass.
ComparisonRecord judge_builtin_state(const PlannedCase& planned) {
  ComparisonRecord rec;
  rec.case_info = case_info_of(planned.loaded);
  rec.tolerance = Tolerance{0, 0};
  rec.expected.variant = "spec";
  rec.expected.renderer = "GLSL 1.20 7.5, derived in double";
  rec.actual.variant = "builtin-state";
  const ReadbackOrFailure r = probe_builtin_state(planned.loaded);
  if (r.failure) {
    rec.status = failure_status(r.failure->kind);
    rec.message = std::string("builtin-state ") + failure_kind_text(r.failure->kind) + ": " +
                  r.failure->message;
    rec.actual.failure = rec.message;
    return rec;
  }
  rec.actual.renderer = r.readback->renderer;
  rec.actual.version = r.readback->version;
  const BuiltinCheck check = check_builtin_state(planned.loaded.scene, *r.readback);
  rec.builtin_state = builtin_state_record(check);
  rec.message = std::to_string(check.checked) + " members checked over " +
                std::to_string(check.draws) + (check.draws == 1 ? " draw" : " draws") + ", " +
                std::to_string(check.mismatches.size()) + " unexplained mismatches, " +
                std::to_string(check.known.size()) + " known, " + std::to_string(check.undefined) +
                " not derived by the spec";
  if (!check.shape_error.empty()) {
    rec.status = Status::fail;
    rec.message = "builtin-state: " + check.shape_error;
  } else if (!check.mismatches.empty()) {
    rec.status = Status::fail;
    rec.message = check.mismatches.front().text() + "; " + rec.message;
  } else if (!check.stale.empty()) {
    rec.status = Status::unexpected_pass;
    rec.message = "recorded deviation " + check.stale.front() +
                  " no longer reproduces at every draw it predicts; " + rec.message;
  } else if (!check.known.empty()) {
    rec.status = Status::expected_fail;
    std::set<std::string> ids;
    for (const BuiltinMismatch& m : check.known) ids.insert(m.deviation);
    for (const std::string& id : ids) {
      for (const BuiltinDeviation* d = builtin_deviations_begin(); d != builtin_deviations_end();
           ++d)
        if (d->id == id) {
          rec.deviation_reason +=
              (rec.deviation_reason.empty() ? "" : "; ") + std::string(d->reason);
          rec.deviation_evidence +=
              (rec.deviation_evidence.empty() ? "" : "; ") + std::string(d->evidence);
        }
    }
  } else {
    rec.status = Status::pass;
  }
  return rec;
}

}  // namespace

CaseResult run_case(const PlannedCase& planned, const std::string& out_dir) {
  CaseResult out;
  std::map<RenderVariant, Rendered> renders;
  for (const RenderVariant& v : planned.renders())
    renders.emplace(v, render_and_save(planned.loaded, v, out_dir, out.unwritten));
  for (const PlannedComparison& p : planned.comparisons)
    out.records.push_back(judge(planned, p, renders, out_dir, out.unwritten));
  if (planned.builtin_state) out.records.push_back(judge_builtin_state(planned));
  return out;
}

}  // namespace glc
