#include "harness/grade/diagnosis.h"

#include <algorithm>
#include <optional>
#include <tuple>

#include "harness/grade/mistakes.h"
#include "harness/grade/reference_render.h"

namespace glc {
namespace {

// The grader's expected image is the reference with llvmpipe's coverage (render_variant with
// softpipe_coverage false), so every mistake is rendered with the same profile.
std::optional<Image> render_reference(const Scene& scene, const std::string& backend,
                                      const DeliberateMistakes& mistakes) {
  return render_reference_in_process(scene, backend, mistakes);
}

// The grader passes warn (every difference excused on an edge) as it passes pass.
bool matches(const CompareResult& result) {
  return result.verdict == Verdict::pass || result.verdict == Verdict::warn;
}

struct Candidate {
  const Mistake* mistake = nullptr;
  int order = 0;  // the catalogue's, for ties
  CompareStats stats{};
  bool match = false;

  // Fewer failing pixels, then fewer over the threshold, then the smaller mean difference, then
  // the catalogue's order: a total order, so the diagnosis is deterministic.
  auto rank() const {
    return std::make_tuple(stats.failing, stats.over_threshold, stats.mean, order);
  }
};

std::string sentence(std::string_view lead, const Mistake& m) {
  return std::string(lead) + " the reference with " + std::string(m.feedback) + ".";
}

}  // namespace

Diagnosis diagnose(const LoadedCase& loaded, const std::string& expected_backend,
                   const Image& student, const Tolerance& tolerance) {
  Diagnosis diagnosis;
  const std::optional<Image> correct = render_reference(loaded.scene, expected_backend, {});
  if (!correct) return diagnosis;
  const CompareResult baseline = compare(*correct, student, tolerance);
  if (matches(baseline) || baseline.verdict == Verdict::size_mismatch) return diagnosis;

  std::vector<Candidate> candidates;
  const std::span<const Mistake> catalogue = mistake_catalogue();
  for (std::size_t i = 0; i < catalogue.size(); ++i) {
    const Mistake& m = catalogue[i];
    const std::optional<Image> image =
        render_reference(scene_with_mistake(loaded.scene, m),
                         backend_with_mistake(expected_backend, m), m.reference);
    // A mistake whose image is the correct one cannot be told apart on this case.
    if (!image || image->rgba8 == correct->rgba8) continue;
    const CompareResult result = compare(*image, student, tolerance);
    candidates.push_back({&m, static_cast<int>(i), result.stats, matches(result)});
  }
  std::sort(candidates.begin(), candidates.end(),
            [](const Candidate& a, const Candidate& b) { return a.rank() < b.rank(); });

  for (const Candidate& c : candidates) {
    if (!c.match) continue;
    diagnosis.mistakes.emplace_back(c.mistake->name);
    if (!diagnosis.feedback.empty()) diagnosis.feedback += " ";
    diagnosis.feedback += sentence("your image matches", *c.mistake);
  }
  if (!diagnosis.mistakes.empty() || candidates.empty()) return diagnosis;

  const Candidate& closest = candidates.front();
  const double explained = 1.0 - static_cast<double>(closest.stats.failing) /
                                     static_cast<double>(baseline.stats.failing);
  if (explained >= kClosestExplainedShare) {
    diagnosis.mistakes.emplace_back(closest.mistake->name);
    diagnosis.feedback = sentence("your image is closest to", *closest.mistake);
  }
  return diagnosis;
}

}  // namespace glc
