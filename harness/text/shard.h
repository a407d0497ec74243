// Which of N shards a name belongs to (`glconform run --shard I/N` for cases, `glconform grade
// --shard I/N` for students): a hash of the name, so the choice is stable across runs and
// machines, independent of which other names exist, and the shards partition any set of names.
#pragma once

#include <string>

namespace glc {

// True when `name` falls in shard `shard_index` (1-based, as CI matrices count) of
// `shard_count`.
bool in_shard(const std::string& name, int shard_index, int shard_count);

}  // namespace glc
