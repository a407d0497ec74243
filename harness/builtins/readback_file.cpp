#include "harness/builtins/readback_file.h"

#include <cinttypes>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "harness/builtins/builtin_members.h"

namespace glc {
namespace {

// %a for a number or an infinity; "nan:" and the 8 hex digits of the bits for a NaN, whose
// payload %a would drop.
std::string float_word(float f) {
  char buf[48];
  if (std::isnan(f)) {
    std::uint32_t bits = 0;
    std::memcpy(&bits, &f, sizeof bits);
    std::snprintf(buf, sizeof buf, "nan:%08" PRIx32, bits);
  } else {
    std::snprintf(buf, sizeof buf, "%a", static_cast<double>(f));
  }
  return buf;
}

bool parse_float_word(const std::string& word, float& f) {
  char* end = nullptr;
  if (word.rfind("nan:", 0) == 0) {
    if (word.size() != 12) return false;
    const unsigned long bits = std::strtoul(word.c_str() + 4, &end, 16);
    const std::uint32_t b = static_cast<std::uint32_t>(bits);
    std::memcpy(&f, &b, sizeof f);
    return *end == '\0' && std::isnan(f);
  }
  f = std::strtof(word.c_str(), &end);
  return end != word.c_str() && *end == '\0' && !std::isnan(f);
}

}  // namespace

void write_builtin_readback(const std::string& path, const BuiltinReadback& readback) {
  std::ofstream out(path, std::ios::binary);
  const std::size_t members =
      readback.draws.empty() ? builtin_members().size() : readback.draws.front().size();
  out << "builtin-state " << readback.draws.size() << " " << members << "\n";
  for (const auto& draw : readback.draws)
    for (const BuiltinTexel& t : draw)
      out << float_word(t[0]) << ' ' << float_word(t[1]) << ' ' << float_word(t[2]) << ' '
          << float_word(t[3]) << '\n';
  out.flush();
  if (!out) throw std::runtime_error(path + ": cannot write the built-in state");
}

std::optional<BuiltinReadback> read_builtin_readback(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::string tag;
  std::size_t draws = 0, members = 0;
  if (!(in >> tag >> draws >> members) || tag != "builtin-state") return std::nullopt;
  // Every row is one texel per member of this program's catalogue; the rows are read one by
  // one, so a header that claims more than the file holds allocates nothing it cannot fill.
  if (members != builtin_members().size()) return std::nullopt;
  BuiltinReadback readback;
  std::string word;
  for (std::size_t d = 0; d < draws; ++d) {
    std::vector<BuiltinTexel> row(members);
    for (BuiltinTexel& t : row)
      for (float& f : t) {
        if (!(in >> word)) return std::nullopt;
        if (!parse_float_word(word, f)) return std::nullopt;
      }
    readback.draws.push_back(std::move(row));
  }
  if (in >> word) return std::nullopt;  // more than the header says
  return readback;
}

}  // namespace glc
