// Reports are rewritten as results arrive; each write goes to a temporary file beside the target
// and is renamed over it, so a reader (or an interrupted run) only ever sees a whole file.
#pragma once

#include <string>

namespace glc {

// Creates missing parent directories. Throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

}  // namespace glc
