// The probe's readback as a file, for a worker to hand to its parent (harness/isolation/
// worker_request.h, `--probe builtin-state`): a line `builtin-state DRAWS MEMBERS`, then one line
// per draw and member with its four floats in C's hexadecimal notation (%a), which carries every
// bit of a number or an infinity, and a NaN as `nan:` and its 8 hexadecimal bits, which %a would
// not keep. Written and read here only.
#pragma once

#include <optional>
#include <string>

#include "harness/builtins/builtin_readback.h"

namespace glc {

// Throws std::runtime_error when the file cannot be written completely.
void write_builtin_readback(const std::string& path, const BuiltinReadback& readback);

// nullopt when the file is missing or malformed, or when its rows do not hold one texel per
// member of builtin_members(); renderer and version are left empty.
std::optional<BuiltinReadback> read_builtin_readback(const std::string& path);

}  // namespace glc
