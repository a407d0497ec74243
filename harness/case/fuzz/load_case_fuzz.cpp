// libFuzzer target for the case loader (docs/fuzzing-and-sanitizers.md): every input is written
// to a case file and loaded with load_case(), exactly as `glconform run` loads a case, with the
// real backend catalog's vocabulary. A CaseError at a 1-based FILE:LINE:COL is the loader's
// answer to bad input; anything else that escapes (another exception, a CaseError without a
// location, a crash, a sanitizer report, a hang) is a finding. Built only with GLC_FUZZ=ON.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

#include "harness/backends/catalog.h"
#include "harness/case/load_case.h"

namespace {

// One private directory per fuzzing process, for the one case file every input is written to.
class CaseFile {
 public:
  CaseFile() {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/glc-fuzz-XXXXXX";
    if (mkdtemp(pattern.data()) == nullptr) {
      std::perror("glc_case_fuzz: mkdtemp");
      std::abort();
    }
    dir_ = pattern;
    path_ = dir_ + "/case.yaml";
  }
  ~CaseFile() {
    std::error_code ignored;
    std::filesystem::remove_all(dir_, ignored);
  }
  CaseFile(const CaseFile&) = delete;
  CaseFile& operator=(const CaseFile&) = delete;

  const std::string& write(const std::uint8_t* data, std::size_t size) {
    std::ofstream out(path_, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
    out.close();
    if (!out) {
      std::fprintf(stderr, "glc_case_fuzz: cannot write %s\n", path_.c_str());
      std::abort();
    }
    return path_;
  }

 private:
  std::string dir_;
  std::string path_;
};

[[noreturn]] void finding(const char* what, const std::string& detail) {
  std::fprintf(stderr, "glc_case_fuzz: %s: %s\n", what, detail.c_str());
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static CaseFile file;
  const std::string& path = file.write(data, size);
  try {
    glc::load_case(path, "cases", glc::backend_vocabulary());
  } catch (const glc::CaseError& e) {
    if (e.line < 1 || e.column < 1) finding("a CaseError without a 1-based location", e.what());
  } catch (const std::exception& e) {
    finding("an exception other than CaseError", e.what());
  } catch (...) {
    finding("an exception other than CaseError", "not a std::exception");
  }
  return 0;
}
