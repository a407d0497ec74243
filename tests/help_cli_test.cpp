// `--help` and `-h` on every subcommand the program lists: usage, options and exit codes on
// stdout, exit 0, whatever else is on the command line (docs/architecture.md "Command line").
#include <regex>
#include <set>
#include <sstream>
#include <string>

#include <catch2/catch.hpp>

#include "tests/run_helpers.h"

using glc::test::run_glconform;

namespace {

// The subcommands `glconform --help` lists, one per line as "  NAME ...".
std::set<std::string> listed_commands() {
  std::set<std::string> names;
  std::istringstream lines(run_glconform("--help").output);
  const std::regex row("^  ([a-z][a-z-]*) .*");
  std::smatch m;
  for (std::string line; std::getline(lines, line);)
    if (std::regex_match(line, m, row)) names.insert(m[1]);
  return names;
}

}  // namespace

TEST_CASE("glconform --help lists every subcommand") {
  const glc::test::CommandResult top = run_glconform("--help");
  CHECK(top.exit_code == 0);
  CHECK(listed_commands() == std::set<std::string>{"bench", "coverage", "diff", "explore",
                                                   "goldens", "grade", "merge", "render", "run",
                                                   "stability", "view"});
}

TEST_CASE("every subcommand answers --help and -h with usage, options and exit codes") {
  for (const std::string& command : listed_commands()) {
    for (const char* flag : {"--help", "-h"}) {
      INFO("glconform " << command << " " << flag);
      const glc::test::CommandResult r = run_glconform(command + " " + std::string(flag));
      CHECK(r.exit_code == 0);
      CHECK(r.output.starts_with("usage: glconform " + command));
      CHECK(r.output.find("\noptions:\n") != std::string::npos);
      CHECK(r.output.find("-h, --help") != std::string::npos);
      CHECK(r.output.find("\nexit: 0 ") != std::string::npos);
    }
  }
}

TEST_CASE("the internal worker command answers --help too, without being listed") {
  const glc::test::CommandResult r = run_glconform("worker --help");
  CHECK(r.exit_code == 0);
  CHECK(r.output.starts_with("usage: glconform worker CASE"));
  CHECK(listed_commands().count("worker") == 0);
}

TEST_CASE("--help wins over other arguments, even ones that would be bad input") {
  // Before, `run --help` read --help as an option needing a value and exited 2.
  for (const char* args :
       {"run --help", "grade --help", "render --help", "render nosuch.yaml -h --backend x",
        "run --jobs 0 --help", "bench --size 0x0 -h"}) {
    INFO("glconform " << args);
    const glc::test::CommandResult r = run_glconform(std::string(args));
    CHECK(r.exit_code == 0);
    CHECK(r.output.starts_with("usage: glconform "));
  }
}
