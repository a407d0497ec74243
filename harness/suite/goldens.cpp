#include "harness/suite/goldens.h"

#include <filesystem>

#include "harness/backends/catalog.h"
#include "harness/compare/probes.h"
#include "harness/image/png_io.h"
#include "harness/report/record.h"
#include "harness/report/stats_text.h"

namespace glc {
namespace {

// A PNG keeps only colours, so the masks must not excuse or exclude anything here.
Image colours_only(Image image) {
  image.edge_mask.clear();
  image.undefined_mask.clear();
  return image;
}

Image render_reference(const LoadedCase& loaded, const std::string& backend) {
  RenderResult r = make_backend(backend)->render(loaded.scene);
  if (!r.image) throw std::runtime_error(backend + ": " + r.failure->message);
  return colours_only(std::move(*r.image));
}

}  // namespace

std::vector<GoldenTarget> golden_targets(const LoadedCase& loaded, const std::string& dir) {
  const std::filesystem::path base = std::filesystem::path(dir) / loaded.name;
  std::vector<GoldenTarget> out = {{loaded.name, "reference", base.string() + ".png"}};
  const Features f = loaded.scene.features();
  // Per-fragment lighting also lights a flat-shaded draw per fragment, with its colour varyings
  // flat (reference_impl/render.cpp), so a flat case has a golden of its own for it too.
  if (f.lighting) out.push_back({loaded.name, "reference-phong", base.string() + ".phong.png"});
  return out;
}

GoldenCheck check_golden(const LoadedCase& loaded, const GoldenTarget& target) {
  GoldenCheck check{target, GoldenState::same, {}, render_reference(loaded, target.backend), {}};
  const ProbeShading skipped =
      target.backend == "reference-phong" ? ProbeShading::vertex : ProbeShading::fragment;
  for (const PixelProbe& p : loaded.expect.probes) {
    if (p.shading == skipped) continue;
    const ProbeRecord r{target.backend, p, check_probe(check.rendered, p)};
    if (!r.outcome.passed) check.failing_probes.push_back(r.text());
  }
  if (!std::filesystem::exists(target.path)) {
    check.state = GoldenState::missing;
    check.detail = "no golden image";
    return check;
  }
  Image golden;
  try {
    golden = read_png(target.path);
  } catch (const std::exception& e) {
    check.state = GoldenState::unreadable;
    check.detail = e.what();
    return check;
  }
  const CompareResult r = compare(golden, check.rendered, {0, 0});
  if (r.verdict == Verdict::size_mismatch) {
    check.state = GoldenState::differs;
    check.detail = "size " + std::to_string(golden.width) + "x" + std::to_string(golden.height) +
                   " is now " + std::to_string(check.rendered.width) + "x" +
                   std::to_string(check.rendered.height);
  } else if (r.verdict != Verdict::pass) {
    check.state = GoldenState::differs;
    check.detail = std::to_string(r.stats.failing) + " pixels differ; " +
                   worst_pixel_text(r.stats) + " (expected = golden, actual = rendered now)";
  }
  return check;
}

}  // namespace glc
