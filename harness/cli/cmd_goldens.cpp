// glconform goldens --check | --update [CASES...]: the reference's images against goldens/.
// Check exits 0 when every golden matches exactly, 1 otherwise; update rewrites what changed
// (each file atomically, after every case has rendered) and is refused under CI=true, where a
// golden must only ever be compared. Bad input (a case that does not load, a bad option): 2.
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

#include "harness/backends/catalog.h"
#include "harness/cli/bad_input.h"
#include "harness/cli/cli.h"
#include "harness/image/png_io.h"
#include "harness/suite/goldens.h"
#include "harness/suite/run_plan.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

constexpr const char* kUsage =
    "usage: glconform goldens --check | --update [CASES...] [--goldens DIR] [--cases-root DIR]";

struct GoldenOptions {
  bool update = false;
  bool mode_given = false;
  std::vector<std::string> paths;
  std::string goldens_dir = "goldens";
  std::string cases_root = "cases";
};

GoldenOptions parse(const Args& args) {
  GoldenOptions o;
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--check" || a == "--update") {
      if (o.mode_given) throw std::invalid_argument("give one of --check and --update");
      o.mode_given = true;
      o.update = a == "--update";
    } else if (a == "--goldens" || a == "--cases-root") {
      if (i + 1 == args.size()) throw std::invalid_argument(a + " needs a value");
      (a == "--goldens" ? o.goldens_dir : o.cases_root) = args[++i];
    } else if (a.starts_with("-")) {
      throw std::invalid_argument("unknown option '" + a + "'");
    } else {
      o.paths.push_back(a);
    }
  }
  if (!o.mode_given) throw std::invalid_argument("give --check or --update");
  if (o.paths.empty()) o.paths.push_back(o.cases_root);
  return o;
}

// CI as the common CI tools read it: set to anything but empty, "0" or "false" (CI=1 too).
std::optional<std::string> ci_value() {
  const char* ci = std::getenv("CI");
  if (ci == nullptr) return std::nullopt;
  std::string value = ci;
  std::string lower;
  for (const char c : value)
    lower += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower.empty() || lower == "0" || lower == "false") return std::nullopt;
  return value;
}

std::vector<GoldenCheck> check_all(const GoldenOptions& o) {
  std::vector<GoldenCheck> checks;
  for (const std::string& file : discover_case_files(o.paths)) {
    const LoadedCase loaded = load_case(file, o.cases_root, backend_vocabulary());
    for (const GoldenTarget& t : golden_targets(loaded, o.goldens_dir))
      checks.push_back(check_golden(loaded, t));
  }
  return checks;
}

const char* state_word(GoldenState s) {
  switch (s) {
    case GoldenState::same:
      return "same";
    case GoldenState::differs:
      return "DIFFERS";
    case GoldenState::missing:
      return "MISSING";
    case GoldenState::unreadable:
      return "UNREADABLE";
  }
  return "?";
}

// A render that fails a probe of its case: its golden, however it matches, is no evidence.
int report_probes(const std::vector<GoldenCheck>& checks) {
  int failing = 0;
  for (const GoldenCheck& c : checks) {
    if (c.failing_probes.empty()) continue;
    ++failing;
    for (const std::string& p : c.failing_probes)
      std::printf("PROBE FAILS %s (%s, case %s): %s\n", c.target.path.c_str(),
                  c.target.backend.c_str(), c.target.case_name.c_str(), p.c_str());
  }
  if (failing)
    std::printf("%d renders fail a probe of their case: the reference or the probe is wrong\n",
                failing);
  return failing;
}

int report_check(const std::vector<GoldenCheck>& checks) {
  const int probe_failures = report_probes(checks);
  int bad = 0;
  for (const GoldenCheck& c : checks) {
    if (c.state == GoldenState::same) continue;
    ++bad;
    std::printf("%s %s (%s, case %s): %s\n", state_word(c.state), c.target.path.c_str(),
                c.target.backend.c_str(), c.target.case_name.c_str(), c.detail.c_str());
  }
  std::printf("%zu goldens: %zu match exactly, %d do not%s\n", checks.size(), checks.size() - bad,
              bad, bad ? "; after review, `glconform goldens --update` rewrites them" : "");
  return bad || probe_failures ? 1 : 0;
}

int update(const std::vector<GoldenCheck>& checks) {
  const int probe_failures = report_probes(checks);
  int changed = 0;
  for (const GoldenCheck& c : checks) {
    if (c.state == GoldenState::same || !c.failing_probes.empty()) continue;
    std::filesystem::create_directories(std::filesystem::path(c.target.path).parent_path());
    write_png(c.target.path, c.rendered);
    ++changed;
    std::printf("%s %s (%s)\n", c.state == GoldenState::missing ? "new" : "updated",
                c.target.path.c_str(), c.detail.c_str());
  }
  std::printf("%d goldens written, %zu unchanged%s\n", changed, checks.size() - changed,
              probe_failures ? " (none whose render fails a probe)" : "");
  return probe_failures ? 1 : 0;
}

}  // namespace

int cmd_goldens(const Args& args) {
  GoldenOptions o;
  std::vector<GoldenCheck> checks;
  if (const auto exit = bad_input_exit("goldens", kUsage, [&] { o = parse(args); })) return *exit;
  if (const std::optional<std::string> ci = ci_value(); o.update && ci) {
    std::fprintf(stderr,
                 "glconform goldens --update: refused because CI=%s; goldens are rewritten "
                 "after review on a developer's machine, and only compared in CI\n",
                 printable(*ci).c_str());
    return kBadInputExit;
  }
  if (const auto exit = bad_input_exit("goldens", kUsage, [&] { checks = check_all(o); }))
    return *exit;
  try {
    return o.update ? update(checks) : report_check(checks);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform goldens: %s\n", e.what());
    return 1;
  }
}

}  // namespace glc
