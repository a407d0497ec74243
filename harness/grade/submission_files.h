// A file a rubric names, looked up in a student's submission folder without leaving it: a
// symbolic link is followed only where it stays inside that folder, so a shader linked to
// /etc/shadow, or to another student's file, is refused and never read; a link loop is a
// message for that student, not an exception that stops the class.
#pragma once

#include <filesystem>
#include <string>
#include <system_error>

namespace glc {

struct SubmissionFile {
  enum class Problem { none, missing, refused };
  Problem problem = Problem::none;
  // For refused: "NAME: symbolic link loop, expected a file", "NAME: symbolic link out of the
  // submission folder, expected a file inside it", ...
  std::string message{};
};

// Checks folder/name (name relative, without "..", as the rubric's loader ensures): missing
// when nothing is there or it is not a regular file, refused when it resolves outside the
// folder or cannot be resolved. Never throws for what is on disk; reads no file's contents.
SubmissionFile check_submission_file(const std::filesystem::path& folder, const std::string& name);

// A file beside where `name` should be whose name is a likely slip for it: the same but for
// letter case, or one letter added, dropped or changed ("Phong.frag", "phong.frg" for
// "phong.frag"). Returns its name (relative like `name`), or "" when there is none. Lists the
// folder only; reads no file.
std::string near_miss(const std::filesystem::path& folder, const std::string& name);

// Whether `path` lies under `folder` (not at it), compared component by component, so /a/b/c
// is under /a/b and /a/bc is not. Both should be canonical (std::filesystem::canonical).
bool path_is_inside(const std::filesystem::path& folder, const std::filesystem::path& path);

// What went wrong resolving a path, for a message "PATH: <this>, expected ...": "symbolic link
// loop" for ELOOP, else the system's message.
std::string path_error_text(const std::error_code& ec);

}  // namespace glc
