// The bad-input corpus through the real program, as a user meets it (docs/case-format.md "Errors"):
// `glconform render FILE --backend reference -o OUT.png` must print the expected
// FILE:LINE:COL: message as its first line on stderr, exit 2, and write nothing.
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <future>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace fs = std::filesystem;

namespace {

struct Outcome {
  std::string name;
  int exit_code = -1;
  std::string first_line;
  bool output_written = false;
};

std::string shell_quoted(const std::string& s) {
  return "'" + s + "'";
}

// Runs the program on tests/bad_cases/NAME.yaml from the repository root.
Outcome run_case(const std::string& name, const fs::path& scratch) {
  Outcome o;
  o.name = name;
  const fs::path output = scratch / (name + ".png");
  const fs::path stderr_file = scratch / (name + ".stderr");
  const std::string command = "cd " + shell_quoted(GLC_SOURCE_DIR) + " && " +
                              shell_quoted(GLC_PROGRAM) + " render tests/bad_cases/" + name +
                              ".yaml --backend reference -o " + shell_quoted(output.string()) +
                              " > /dev/null 2> " + shell_quoted(stderr_file.string());
  const int status = std::system(command.c_str());
  o.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  std::getline(std::ifstream(stderr_file), o.first_line);
  o.output_written = fs::exists(output);
  return o;
}

std::vector<std::string> corpus_names() {
  std::vector<std::string> names;
  for (const fs::directory_entry& e :
       fs::directory_iterator(fs::path(GLC_SOURCE_DIR) / "tests/bad_cases"))
    if (e.path().extension() == ".yaml") names.push_back(e.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

std::string expected_line(const std::string& name) {
  std::string line;
  const fs::path corpus = fs::path(GLC_SOURCE_DIR) / "tests/bad_cases";
  std::getline(std::ifstream(corpus / (name + ".yaml.expected")), line);
  return line;
}

}  // namespace

TEST_CASE("glconform render rejects every bad case: expected first line, exit 2, no output") {
  const fs::path scratch = fs::path(GLC_BINARY_DIR) / "bad_cases_test";
  fs::remove_all(scratch);
  fs::create_directories(scratch);
  const std::vector<std::string> names = corpus_names();
  REQUIRE(names.size() >= 200);  // every reliability defect has its inputs here
  // A few processes at a time: each run is mostly program start-up.
  constexpr std::size_t kParallel = 4;
  for (std::size_t start = 0; start < names.size(); start += kParallel) {
    std::vector<std::future<Outcome>> running;
    for (std::size_t i = start; i < std::min(names.size(), start + kParallel); ++i)
      running.push_back(std::async(std::launch::async, run_case, names[i], scratch));
    for (std::future<Outcome>& f : running) {
      const Outcome o = f.get();
      INFO("tests/bad_cases/" << o.name << ".yaml");
      const std::string expected = expected_line(o.name);
      REQUIRE_FALSE(expected.empty());
      CHECK(o.first_line == expected);
      CHECK(o.exit_code == 2);
      CHECK_FALSE(o.output_written);
    }
  }
}
