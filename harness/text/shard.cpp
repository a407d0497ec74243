#include "harness/text/shard.h"

#include <cstdint>

namespace glc {
namespace {

// 64-bit FNV-1a: fixed constants, no dependence on the standard library's std::hash.
std::uint64_t fnv1a(const std::string& text) {
  std::uint64_t h = 14695981039346656037ull;
  for (const char c : text) {
    h ^= static_cast<unsigned char>(c);
    h *= 1099511628211ull;
  }
  return h;
}

}  // namespace

bool in_shard(const std::string& name, int shard_index, int shard_count) {
  return static_cast<int>(fnv1a(name) % static_cast<std::uint64_t>(shard_count)) == shard_index - 1;
}

}  // namespace glc
