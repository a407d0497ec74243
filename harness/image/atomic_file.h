// The one way a file people or CI read is written (docs/conventions.md "Errors and exit codes"):
// into a temporary file beside the target, every write, the fsync and the close checked, then
// renamed over the target. A reader (or an interrupted run) only ever sees a whole file, and a
// file that could not be written completely never appears under its name. It lives in image/,
// the first folder that writes files, so that PNGs (png_io.h) and reports (report/) share it.
#pragma once

#include <string>
#include <string_view>

namespace glc {

// Creates missing parent directories. On any failure (a directory, the temporary file, a short
// write, fsync, close or the rename) the temporary file is removed, whatever was at `path`
// before is left as it was, and std::runtime_error says which file and the OS error:
// "PATH: not written: write failed after 4096 of 9000 bytes: File too large".
void write_file_atomically(const std::string& path, std::string_view content);

}  // namespace glc
