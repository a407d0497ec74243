// A full disk during `run` and `goldens --update`, simulated without root: the program runs in a
// child whose files may not grow past a few hundred bytes (RLIMIT_FSIZE, with SIGXFSZ ignored,
// which survives exec), so every write past that fails with EFBIG as it would with ENOSPC.
// Whatever could not be written must fail the command with its documented exit code, name the
// file and the OS error, and leave neither a temporary file nor a partial file under its name.
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>
#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

#include <csignal>
#include <cstring>
#include <vector>

#include "harness/image/png_io.h"
#include "tests/run_helpers.h"

extern char** environ;

namespace glc::test {
namespace {

const std::string kFloatCompare =
    "expect:\n  compare:\n    - {expected: reference, actual: reference-float}\n";

// Runs build/glconform with `arguments` and CI unset, no file it writes allowed past
// `max_file_bytes`; stdout and stderr together in the result.
CommandResult run_with_file_limit(const std::vector<std::string>& arguments,
                                  rlim_t max_file_bytes) {
  std::vector<std::string> environment;
  for (char** e = environ; *e; ++e)
    if (std::strncmp(*e, "CI=", 3) != 0) environment.emplace_back(*e);
  std::vector<char*> envp, argv = {const_cast<char*>(GLC_PROGRAM)};
  for (std::string& e : environment) envp.push_back(e.data());
  envp.push_back(nullptr);
  for (const std::string& a : arguments) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int out[2];
  REQUIRE(::pipe(out) == 0);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    ::dup2(out[1], 1);
    ::dup2(out[1], 2);
    ::close(out[0]);
    ::close(out[1]);
    const rlimit limit{max_file_bytes, max_file_bytes};
    ::setrlimit(RLIMIT_FSIZE, &limit);
    ::signal(SIGXFSZ, SIG_IGN);
    ::execve(GLC_PROGRAM, argv.data(), envp.data());
    ::_exit(127);
  }
  ::close(out[1]);
  CommandResult result;
  char buffer[4096];
  for (ssize_t n; (n = ::read(out[0], buffer, sizeof buffer)) != 0;)
    if (n > 0) result.output.append(buffer, static_cast<std::size_t>(n));
  ::close(out[0]);
  int status = 0;
  ::waitpid(pid, &status, 0);
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return result;
}

std::vector<fs::path> files_under(const fs::path& dir) {
  std::vector<fs::path> files;
  if (fs::exists(dir))
    for (const auto& entry : fs::recursive_directory_iterator(dir))
      if (entry.is_regular_file()) files.push_back(entry.path());
  return files;
}

// No temporary file left, and every PNG under its final name decodes in full.
void check_no_partial_files(const fs::path& dir) {
  for (const fs::path& file : files_under(dir)) {
    INFO(file);
    CHECK(file.filename().string().find(".tmp") == std::string::npos);
    CHECK(fs::file_size(file) > 0);
    if (file.extension() == ".png") CHECK_NOTHROW(read_png(file.string()));
  }
}

TEST_CASE("goldens --update on a full disk exits 1, names the file and leaves the old golden") {
  const fs::path dir = fresh_dir("disk_goldens");
  write_text(dir / "cases/demo/lit.yaml", sphere_case());
  const std::vector<std::string> args = {"goldens",
                                         "--update",
                                         (dir / "cases").string(),
                                         "--cases-root",
                                         (dir / "cases").string(),
                                         "--goldens",
                                         (dir / "goldens").string()};
  const CommandResult first = run_with_file_limit(args, RLIM_INFINITY);
  INFO(first.output);
  REQUIRE(first.exit_code == 0);
  const fs::path golden = dir / "goldens/demo/lit.png";
  const std::string old_bytes = read_text(golden);
  REQUIRE(old_bytes.size() > 400);  // so that a limit of 256 bytes truncates it

  // Another clear colour: both goldens differ now, so both are rewritten.
  write_text(dir / "cases/demo/lit.yaml", sphere_case() + "clear: [0.1, 0.2, 0.3, 1]\n");
  const CommandResult full = run_with_file_limit(args, 256);
  INFO(full.output);
  CHECK(full.exit_code == 1);
  CHECK_THAT(full.output, Catch::Contains("demo/lit") && Catch::Contains(std::strerror(EFBIG)));
  CHECK_THAT(full.output, !Catch::Contains("goldens written"));
  CHECK(read_text(golden) == old_bytes);
  check_no_partial_files(dir / "goldens");
}

std::vector<std::string> run_args(const fs::path& dir) {
  return {"run",   (dir / "cases").string(), "--cases-root", (dir / "cases").string(),
          "--out", (dir / "out").string(),   "--junit",      (dir / "out/junit.xml").string()};
}

void write_run_cases(const fs::path& dir) {
  write_text(dir / "cases/demo/a.yaml", sphere_case(kFloatCompare));
  write_text(dir / "cases/demo/b.yaml", sphere_case(kFloatCompare));
}

// Runs to completion without a limit first, so that a complete, passing report of an earlier
// run is what the failing run must not leave behind as its own.
void run_to_completion(const fs::path& dir) {
  fs::remove_all(dir / "out");
  const CommandResult pass = run_with_file_limit(run_args(dir), RLIM_INFINITY);
  INFO(pass.output);
  REQUIRE(pass.exit_code == 0);
  REQUIRE(fs::file_size(dir / "out/report.html") > 4096);
  REQUIRE(fs::file_size(dir / "out/results.json") > 300);
}

// Exit 4, the file and the error named, nothing partial or temporary left, and what is left
// under a report's name this run's, marked incomplete.
void check_failed_run(const fs::path& dir, const CommandResult& full, const std::string& path,
                      const std::string& error) {
  INFO(full.output);
  CHECK(full.exit_code == 4);
  CHECK_THAT(full.output, Catch::Contains(path + ": not written: " + error));
  CHECK_THAT(full.output, Catch::Contains("the run stops after the cases in flight"));
  CHECK_THAT(full.output, Catch::Contains(": FAIL\n"));
  CHECK_FALSE(fs::exists(path));  // not the earlier run's file either
  check_no_partial_files(dir / "out");
  if (fs::exists(dir / "out/results.json"))
    CHECK_FALSE(YAML::LoadFile((dir / "out/results.json").string())["complete"].as<bool>());
  if (fs::exists(dir / "out/report.html"))
    CHECK_THAT(read_text(dir / "out/report.html"),
               Catch::Contains("INCOMPLETE") && Catch::EndsWith("</html>\n"));
}

TEST_CASE("run exits 4 when report.html cannot be written, and leaves no earlier report.html") {
  const fs::path dir = fresh_dir("disk_run_html");
  write_run_cases(dir);
  run_to_completion(dir);
  // 4 KiB: the first results.json fits, report.html (its style and script alone) does not.
  const CommandResult full = run_with_file_limit(run_args(dir), 4096);
  check_failed_run(dir, full, (dir / "out/report.html").string(), "write failed after 4096 of ");
  CHECK_THAT(full.output, Catch::Contains(std::strerror(EFBIG)));
  CHECK_THAT(full.output, Catch::Contains("0 cases, 0 comparisons"));  // it stopped at once
  CHECK(fs::exists(dir / "out/results.json"));
}

TEST_CASE("run exits 4 when no file can be written, and leaves no report of the earlier run") {
  const fs::path dir = fresh_dir("disk_run_nothing");
  write_run_cases(dir);
  run_to_completion(dir);
  const CommandResult full = run_with_file_limit(run_args(dir), 300);
  check_failed_run(dir, full, (dir / "out/results.json").string(), "write failed after 300 of ");
  CHECK_THAT(full.output, Catch::Contains(std::strerror(EFBIG)));
  CHECK_FALSE(fs::exists(dir / "out/report.html"));
  // The one file small enough is this run's: no testcase yet, where the earlier run had two.
  CHECK_THAT(read_text(dir / "out/junit.xml"), Catch::Contains("tests=\"0\""));
}

// The renders write their own files (a worker's image) into the temporary folder, so an image
// of the report is refused here by a file where its folder must go, not by a size limit.
TEST_CASE("run exits 4 when an image cannot be written, and says so in the report") {
  const fs::path dir = fresh_dir("disk_run_image");
  write_run_cases(dir);
  run_to_completion(dir);
  fs::remove_all(dir / "out/images/demo/a");
  write_text(dir / "out/images/demo/a", "not a folder");
  const CommandResult full = run_with_file_limit(run_args(dir), RLIM_INFINITY);
  check_failed_run(dir, full, (dir / "out/images/demo/a/reference.png").string(),
                   "cannot create directory " + (dir / "out/images/demo/a").string() + ": ");
  const std::string html = read_text(dir / "out/report.html");
  CHECK_THAT(html, Catch::Contains("files of this report could not be written"));
  CHECK_THAT(html, Catch::Contains("demo/a") && !Catch::Contains("demo/b"));  // it stopped
}

}  // namespace
}  // namespace glc::test
