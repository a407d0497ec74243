#include "harness/view/view_session.h"

#include <algorithm>

#include "harness/backends/catalog.h"
#include "harness/compare/compare.h"
#include "harness/compare/heatmap.h"
#include "harness/isolation/render_case.h"
#include "harness/isolation/render_info.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

Image grey(int width, int height) {
  Image image(width, height);
  std::fill(image.rgba8.begin(), image.rgba8.end(), std::uint8_t{64});
  return image;
}

void print_warnings(const LoadedCase& loaded, std::FILE* log) {
  for (const CaseWarning& w : loaded.warnings) std::fprintf(log, "%s\n", w.to_string().c_str());
}

fs::file_time_type modification_time(const std::string& path) {
  std::error_code ec;
  const fs::file_time_type t = fs::last_write_time(path, ec);
  return ec ? fs::file_time_type{} : t;
}

}  // namespace

ViewSession::ViewSession(std::string case_path, std::string backend, std::FILE* log)
    : case_path_(std::move(case_path)),
      backend_(std::move(backend)),
      log_(log),
      loaded_(load_case(case_path_, "cases", backend_vocabulary())),
      mtime_(modification_time(case_path_)),
      image_(grey(loaded_.scene.width, loaded_.scene.height)) {
  print_warnings(loaded_, log_);
}

void ViewSession::poll_file() {
  const fs::file_time_type now = modification_time(case_path_);
  // An editor that saves by rename leaves no file for a moment: wait for the new one.
  if (now == fs::file_time_type{} || now == mtime_) return;
  mtime_ = now;
  try {
    loaded_ = load_case(case_path_, "cases", backend_vocabulary());
    std::fprintf(log_, "view: reloaded %s\n", case_path_.c_str());
    print_warnings(loaded_, log_);
    stale_ = true;
  } catch (const CaseError& e) {
    std::fprintf(log_, "%s\n", e.what());
  }
  std::fflush(log_);
}

void ViewSession::set_backend(const std::string& backend) {
  if (backend == backend_) return;
  backend_ = backend;
  stale_ = true;
}

void ViewSession::toggle_diff() {
  diff_ = !diff_;
  if (diff_ && !stale_) render_diff();  // else update() makes it with the image
}

bool ViewSession::update() {
  if (!stale_) return false;
  stale_ = false;
  render();
  if (diff_) render_diff();
  return true;
}

void ViewSession::render() {
  const RenderResult r = render_variant(loaded_, RenderVariant{backend_, false});
  if (r.failure) {
    status_ = failure_kind_name(r.failure->kind);
    std::fprintf(log_, "view: %s: %s: %s (showing the last good image)\n", backend_.c_str(),
                 status_.c_str(), r.failure->message.c_str());
  } else {
    image_ = *r.image;
    status_ = r.renderer;
    std::fprintf(log_, "view: %s: %.3f ms (%s)\n", backend_.c_str(), r.seconds * 1000,
                 r.renderer.c_str());
  }
  std::fflush(log_);
}

void ViewSession::render_diff() {
  const RenderVariant v = modelling_variant(modelling_reference(backend_).backend, backend_);
  const RenderResult expected = render_variant(loaded_, v);
  if (expected.failure || expected.image->width != image_.width ||
      expected.image->height != image_.height) {
    std::fprintf(log_,
                 "view: no diff: the reference and the shown image differ in size or "
                 "the reference failed\n");
    diff_image_ = image_;
    return;
  }
  const CompareResult c = compare(*expected.image, image_, {1, 1});
  diff_image_ = heatmap(*expected.image, c);
  std::fprintf(log_,
               "view: %s against %s: %s, max %d LSB, %ld pixels over 1 LSB (%ld excused on "
               "edges)\n",
               backend_.c_str(), v.label().c_str(), verdict_name(c.verdict), c.stats.max_difference,
               c.stats.over_threshold, c.stats.edge_excused);
  std::fflush(log_);
}

std::string ViewSession::title() const {
  return "glconform view: " + loaded_.name + " - " + backend_ + (diff_ ? " [diff]" : "") + " - " +
         status_;
}

}  // namespace glc
