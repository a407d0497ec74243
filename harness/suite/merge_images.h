// The images of a shard's report placed in the merged report (`glconform merge`): every file a
// record names, at the same path relative to the report's folder, hard-linked where the two
// folders share a file system and copied where they do not.
#pragma once

#include <string>
#include <vector>

#include "harness/report/record.h"

namespace glc {

// The files the records name (renders, heatmaps, error masks), each once, in record order,
// relative to the report's folder.
std::vector<std::string> report_images(const RunReport& report);

// Whether a record's image path stays inside the report's folder: relative, with no "..".
bool inside_report(const std::string& relative_path);

// Makes `to` (and its folders) hold the file `from`: a hard link made under a temporary name
// and renamed over `to`, or, where linking fails (another file system), a copy written by
// write_file_atomically. `to` is never a partial file. Throws std::runtime_error naming `to`
// and the OS error.
void place_file(const std::string& from, const std::string& to);

}  // namespace glc
