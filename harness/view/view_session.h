// What `glconform view` shows, without the window: the case as last loaded successfully, the
// chosen backend's image of it, and the diff against the double reference of the same shading.
// The case file is polled for changes; a bad edit is reported and the last good image stays.
#pragma once

#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "harness/case/load_case.h"
#include "scene/image.h"

namespace glc {

class ViewSession {
 public:
  // Loads the case; throws CaseError when it is bad (the caller exits 2).
  ViewSession(std::string case_path, std::string backend, std::FILE* log);

  // Reloads the case when the file's modification time changed. A bad edit prints the loader's
  // FILE:LINE:COL message to the log and keeps the last good case and image.
  void poll_file();
  void set_backend(const std::string& backend);
  void toggle_diff();

  // Renders when the case or the backend changed since the last render. True when the image
  // to show changed.
  bool update();

  // The backend's image, or its difference heatmap against the reference in diff mode; before
  // any render succeeded, the case's size filled with grey.
  const Image& shown() const { return diff_ ? diff_image_ : image_; }
  std::string title() const;

 private:
  void render();
  void render_diff();

  std::string case_path_;
  std::string backend_;
  std::FILE* log_;
  LoadedCase loaded_;
  std::filesystem::file_time_type mtime_{};
  bool stale_ = true;  // the image does not show the current case and backend
  bool diff_ = false;
  Image image_;
  Image diff_image_;
  std::string status_;  // the last render's outcome, for the title
};

}  // namespace glc
