#include "harness/bench/bench_sweep.h"

#include <algorithm>
#include <map>

#include "harness/backends/catalog.h"
#include "harness/isolation/isolated_render.h"
#include "harness/isolation/render_info.h"

namespace glc {
namespace {

TimedRender time_backend(const LoadedCase& loaded, const Scene& scene, const std::string& backend,
                         const BenchOptions& options) {
  if (std::optional<std::string> why =
          cannot_render(backend, loaded.expect.reference_only, loaded.expect.require)) {
    TimedRender refused;
    refused.failure = RenderFailure{RenderFailure::Kind::not_supported, *why};
    return refused;
  }
  if (needs_isolation(backend))
    return time_isolated(loaded.path, backend, options.repeat, options.size);
  std::unique_ptr<Backend> b = make_backend(backend);
  return time_renders(*b, scene, options.repeat);
}

// The accuracy references of one case, each rendered once (the reference is deterministic).
class ReferenceImages {
 public:
  explicit ReferenceImages(const Scene& scene) : scene_(scene) {}

  void remember(const RenderVariant& v, const Image& image) { images_.emplace(v.label(), image); }

  const Image& get(const RenderVariant& v) {
    auto it = images_.find(v.label());
    if (it != images_.end()) return it->second;
    RenderResult r = make_backend(BackendRequest{v.backend, v.coverage_profile()})->render(scene_);
    if (r.failure) throw std::runtime_error(v.label() + ": " + r.failure->message);
    return images_.emplace(v.label(), std::move(*r.image)).first->second;
  }

 private:
  const Scene& scene_;
  std::map<std::string, Image> images_;
};

void print_progress(std::FILE* out, const std::string& name, const BenchRow& row) {
  if (row.failure)
    std::fprintf(out, "bench: %s x %s: %s: %s\n", name.c_str(), row.backend.c_str(),
                 failure_kind_name(row.failure->kind), row.failure->message.c_str());
  else
    std::fprintf(out, "bench: %s x %s: median %.3f ms, max difference %d LSB\n", name.c_str(),
                 row.backend.c_str(), row.timing->median * 1000, row.accuracy.max_difference);
  std::fflush(out);
}

BenchRow make_row(const std::string& backend, const TimedRender& timed,
                  ReferenceImages& references) {
  BenchRow row;
  row.backend = backend;
  row.accuracy_reference = accuracy_reference_for(backend);
  if (timed.failure) {
    row.failure = timed.failure;
    return row;
  }
  row.timing = summarize(timed.seconds);
  row.renderer = timed.renderer;
  row.accuracy = compare(references.get(row.accuracy_reference), *timed.image, {1, 0}).stats;
  return row;
}

}  // namespace

TimingSummary summarize(std::vector<double> seconds) {
  std::sort(seconds.begin(), seconds.end());
  const std::size_t n = seconds.size();
  const double median = n % 2 ? seconds[n / 2] : (seconds[n / 2 - 1] + seconds[n / 2]) / 2;
  return {median, seconds.front(), seconds.back()};
}

RenderVariant accuracy_reference_for(const std::string& backend) {
  return modelling_variant(modelling_reference(backend).backend, backend);
}

BenchCase bench_case(const LoadedCase& loaded, const BenchOptions& options, std::FILE* progress) {
  Scene scene = loaded.scene;
  apply_size(scene, options.size);
  BenchCase result{loaded.name, scene.width, scene.height, options.repeat, std::nullopt, {}};
  ReferenceImages references(scene);
  // The reference is timed first, whether or not it is listed, so every ratio has its
  // denominator from this run.
  const TimedRender reference = time_backend(loaded, scene, "reference", options);
  if (!reference.failure) {
    result.reference = summarize(reference.seconds);
    references.remember(accuracy_reference_for("reference"), *reference.image);
  }
  for (const std::string& backend : options.backends) {
    const TimedRender timed =
        backend == "reference" ? reference : time_backend(loaded, scene, backend, options);
    result.rows.push_back(make_row(backend, timed, references));
    print_progress(progress, result.name, result.rows.back());
  }
  return result;
}

}  // namespace glc
