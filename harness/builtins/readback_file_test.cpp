// The worker's readback file (readback_file.h): every float written with %a comes back with the
// same bits, and a file that does not hold what its header says is refused.
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <limits>
#include <sstream>
#include <string>

#include <unistd.h>

#include <catch2/catch.hpp>

#include "harness/builtins/builtin_members.h"
#include "harness/builtins/readback_file.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

float from_bits(std::uint32_t bits) {
  float f = 0;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

std::uint32_t bits_of(float f) {
  std::uint32_t bits = 0;
  std::memcpy(&bits, &f, sizeof bits);
  return bits;
}

// A file under the temporary directory, removed when the test ends.
class TempFile {
 public:
  explicit TempFile(const std::string& tag)
      : path_(fs::temp_directory_path() /
              ("glc_readback_file_test_" + std::to_string(::getpid()) + "_" + tag + ".txt")) {}
  ~TempFile() {
    std::error_code ignored;
    fs::remove(path_, ignored);
  }
  TempFile(const TempFile&) = delete;
  TempFile& operator=(const TempFile&) = delete;

  std::string path() const { return path_.string(); }
  void write(const std::string& text) const {
    std::ofstream out(path_, std::ios::binary);
    out << text;
  }
  std::string read() const {
    std::ifstream in(path_, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
  }

 private:
  fs::path path_;
};

// 2 draws x 185 members: the special floats first, then bit patterns from a fixed generator
// (NaNs among them replaced by the x86 default NaN, which %a prints as -nan).
BuiltinReadback awkward_readback() {
  const float one_up = std::nextafter(1.0f, 2.0f);
  const float specials[] = {
      std::numeric_limits<float>::quiet_NaN(),
      -std::numeric_limits<float>::quiet_NaN(),
      std::numeric_limits<float>::infinity(),
      -std::numeric_limits<float>::infinity(),
      -0.0f,
      0.0f,
      std::numeric_limits<float>::denorm_min(),
      -std::numeric_limits<float>::denorm_min(),
      from_bits(0x007fffff),  // the largest denormal
      from_bits(0x00400001),
      std::numeric_limits<float>::min(),
      std::nextafter(std::numeric_limits<float>::min(), 0.0f),
      std::numeric_limits<float>::max(),
      -std::numeric_limits<float>::max(),
      1.0f,
      one_up,
      std::nextafter(1.0f, 0.0f),
      std::nextafter(one_up, 2.0f),
      0.1f,
      std::nextafter(0.1f, 1.0f),
      -0.7f,
      std::nextafter(-0.7f, -1.0f),
      16777216.0f,
      16777218.0f,
  };
  BuiltinReadback readback;
  std::uint32_t state = 12345;
  std::size_t next_special = 0;
  for (int d = 0; d < 2; ++d) {
    std::vector<BuiltinTexel> row(builtin_members().size());
    for (BuiltinTexel& t : row)
      for (float& f : t) {
        if (next_special < std::size(specials)) {
          f = specials[next_special++];
          continue;
        }
        state = state * 1664525u + 1013904223u;
        f = from_bits(state);
        if (std::isnan(f)) f = from_bits(0xffc00000);
      }
    readback.draws.push_back(std::move(row));
  }
  return readback;
}

TEST_CASE("every bit of a readback survives the file, NaN, infinities, -0 and denormals too",
          "[builtins][readback_file]") {
  const BuiltinReadback written = awkward_readback();
  const TempFile file("round_trip");
  write_builtin_readback(file.path(), written);
  CHECK(file.read().rfind("builtin-state 2 185\n", 0) == 0);
  const std::optional<BuiltinReadback> read = read_builtin_readback(file.path());
  REQUIRE(read.has_value());
  REQUIRE(read->draws.size() == 2u);
  CHECK(read->renderer.empty());
  CHECK(read->version.empty());
  for (std::size_t d = 0; d < 2; ++d) {
    REQUIRE(read->draws[d].size() == 185u);
    for (std::size_t i = 0; i < 185; ++i)
      for (std::size_t k = 0; k < 4; ++k) {
        const float w = written.draws[d][i][k];
        const float r = read->draws[d][i][k];
        INFO("draw " << d << ", member " << i << ", component " << k << ": wrote 0x" << std::hex
                     << bits_of(w) << ", read 0x" << bits_of(r));
        CHECK(std::memcmp(&w, &r, sizeof w) == 0);
      }
  }
  // The 1-ulp neighbours stay distinct and -0 keeps its sign.
  CHECK(bits_of(read->draws[0][3][3]) == bits_of(std::nextafter(1.0f, 2.0f)));
  CHECK(bits_of(read->draws[0][3][2]) == bits_of(1.0f));
  CHECK(bits_of(read->draws[0][1][0]) == 0x80000000u);
  CHECK(bits_of(read->draws[0][1][2]) == 0x00000001u);
}

TEST_CASE("a readback with no draws survives the file", "[builtins][readback_file]") {
  const TempFile file("empty");
  write_builtin_readback(file.path(), BuiltinReadback{});
  CHECK(file.read() == "builtin-state 0 " + std::to_string(builtin_members().size()) + "\n");
  const std::optional<BuiltinReadback> read = read_builtin_readback(file.path());
  REQUIRE(read.has_value());
  CHECK(read->draws.empty());
}

TEST_CASE("a file that does not hold what its header says is refused",
          "[builtins][readback_file]") {
  const std::size_t n = builtin_members().size();
  const std::string members = std::to_string(n);
  BuiltinReadback small;
  small.draws = {std::vector<BuiltinTexel>(n, BuiltinTexel{1, 2, 3, 4}),
                 std::vector<BuiltinTexel>(n, BuiltinTexel{0.5f, 0.25f, 0, -0.0f})};
  const TempFile file("malformed");
  write_builtin_readback(file.path(), small);
  const std::string good = file.read();
  REQUIRE(good.rfind("builtin-state 2 " + members + "\n", 0) == 0);
  REQUIRE(read_builtin_readback(file.path()).has_value());

  const auto refused = [&](const std::string& text) {
    file.write(text);
    return !read_builtin_readback(file.path()).has_value();
  };
  SECTION("a bad header") {
    CHECK(refused("builtin-stat" + good.substr(std::string("builtin-state").size())));
    CHECK(refused("builtin-state two 2\n" + good.substr(good.find('\n') + 1)));
    CHECK(refused("builtin-state 2\n"));
    CHECK(refused(""));
    CHECK(refused("0x1p+0 0x1p+0 0x1p+0 0x1p+0\n"));
  }
  SECTION("too few values") {
    // The last line lost; then only its last value lost.
    const std::string shorter = good.substr(0, good.rfind('\n', good.size() - 2) + 1);
    CHECK(refused(shorter));
    CHECK(refused(good.substr(0, good.rfind(' ')) + "\n"));
    CHECK(refused("builtin-state 3 " + members + "\n" + good.substr(good.find('\n') + 1)));
  }
  SECTION("extra values") {
    CHECK(refused(good + "0x0p+0\n"));
    CHECK(refused(good + "0x1p+0 0x1p+0 0x1p+0 0x1p+0\n"));
    CHECK(refused("builtin-state 1 " + members + "\n" + good.substr(good.find('\n') + 1)));
  }
  SECTION("a value that is not a float") {
    std::string bad = good;
    bad.replace(bad.find("0x1p+0"), 6, "0x1p+0z");
    CHECK(refused(bad));
    bad = good;
    bad.replace(bad.find("0x1p+0"), 6, "one");
    CHECK(refused(bad));
  }
  SECTION("a missing file") {
    CHECK_FALSE(read_builtin_readback(file.path() + ".absent").has_value());
  }
}

// A header's member count of -1 (which operator>> reads as SIZE_MAX), 2^60 or 3 is not the
// catalogue's: refused before anything is allocated, never thrown.
TEST_CASE("a header with an impossible member count is refused, not thrown",
          "[builtins][readback_file]") {
  const TempFile file("huge");
  for (const std::string header :
       {"builtin-state 1 -1\n", "builtin-state 1 1152921504606846976\n", "builtin-state 1 3\n"}) {
    INFO(header);
    file.write(header + "0x0p+0 0x0p+0 0x0p+0 0x0p+0\n");
    std::optional<BuiltinReadback> read;
    CHECK_NOTHROW(read = read_builtin_readback(file.path()));
    CHECK_FALSE(read.has_value());
  }
}

// printf's %a prints every NaN as "nan" or "-nan", which would lose a payload (0x7fc00001, a
// signalling 0x7f800001); the file writes a NaN's bits instead.
TEST_CASE("a NaN's payload survives the file", "[builtins][readback_file]") {
  BuiltinReadback written;
  written.draws = {std::vector<BuiltinTexel>(builtin_members().size())};
  written.draws[0][0] = {from_bits(0x7fc00001), from_bits(0x7f800001), from_bits(0xffc12345),
                         from_bits(0x7fffffff)};
  const TempFile file("nan_payload");
  write_builtin_readback(file.path(), written);
  const std::optional<BuiltinReadback> read = read_builtin_readback(file.path());
  REQUIRE(read.has_value());
  for (std::size_t k = 0; k < 4; ++k) {
    INFO("component " << k);
    CHECK(bits_of(read->draws[0][0][k]) == bits_of(written.draws[0][0][k]));
  }
}

TEST_CASE("a readback that cannot be written throws, naming the file",
          "[builtins][readback_file]") {
  const std::string path = (fs::temp_directory_path() / "glc_no_such_directory" / "x.txt").string();
  REQUIRE_FALSE(fs::exists(fs::path(path).parent_path()));
  try {
    write_builtin_readback(path, awkward_readback());
    FAIL("no exception");
  } catch (const std::runtime_error& e) {
    CHECK(std::string(e.what()).find(path) != std::string::npos);
  }
}

}  // namespace
}  // namespace glc
