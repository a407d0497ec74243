#include "harness/cli/cli.h"

#include <algorithm>
#include <cstdio>
#include <string>
#include <string_view>

#include "harness/backends/catalog.h"
#include "harness/cli/command_help.h"
#include "harness/isolation/worker.h"

namespace glc {

namespace {

struct Command {
  std::string_view name;
  int (*run)(const Args&);
  std::string_view usage;
  const char* const* help;  // `glconform NAME --help` (command_help.cpp)
};

constexpr Command kCommands[] = {
    {"run", cmd_run,
     "run [PATHS...] [--backends A,B] [--out DIR] [--junit FILE] [-j N] [--shard I/N] "
     "[--filter RE]\n      render and compare every case; exit 0 pass, 1 fail, 2 bad input, 4 "
     "report not written",
     &kRunHelp},
    {"merge", cmd_merge,
     "merge DIR... --out DIR [--junit FILE] [--allow-incomplete]\n      join the reports of "
     "`run --shard I/N`; exit 0 pass, 1 fail, 2 bad input, 4 report not written",
     &kMergeHelp},
    {"render", cmd_render,
     "render CASE --backend B -o OUT.png [--timeout S] [--egl-device N]\n      one case, one "
     "backend; exit 0 ok, 1 render failed, 2 bad input, 3 backend not supported here",
     &kRenderHelp},
    {"diff", cmd_diff,
     "diff A.png B.png [--threshold N] [--edge N] [-o HEAT.png]\n      compare two images "
     "(exit 0 pass, 1 warn, 2 fail, 3 size mismatch, 4 file error)",
     &kDiffHelp},
    {"goldens", cmd_goldens, "goldens --check | --update\n      reference images vs goldens/",
     &kGoldensHelp},
    {"grade", cmd_grade,
     "grade SUBMISSIONS --rubric R --out DIR [-j N] [--timeout S] | --submission DIR --rubric R "
     "--results FILE\n      one report per student (Gradescope's results.json), DIR/class.csv "
     "and DIR/index.html (examples/grading/README.md)",
     &kGradeHelp},
    {"bench", cmd_bench,
     "bench [CASES...] [--backends A,B] [--repeat N] [--size WxH] [--out DIR]\n      speed vs "
     "accuracy sweep: DIR/bench.csv, DIR/bench.svg, a table of time ratios to the reference;\n"
     "      --sweep: every shading against the analytic ground truth, DIR/sweep.{csv,md,svg}",
     &kBenchHelp},
    {"stability", cmd_stability,
     "stability [CASES...] [--backends A,B|none] [--out FILE]\n      float vs double, Mesa vs "
     "double and NaN/Inf per case (default cases/extremes), as Markdown",
     &kStabilityHelp},
    {"coverage", cmd_coverage,
     "coverage [PATHS...] [--out DIR]\n      which GL parameter, mode and boundary value each case "
     "reaches; exit 0 all reached, 1 a row not reached, 2 bad input",
     &kCoverageHelp},
    {"explore", cmd_explore,
     "explore [--budget 10m] [--seed S] [--out DIR] [-j N] [--backends A,B] [--scenes N]\n"
     "      random scenes on every compared pair; each disagreement minimized to a case in "
     "DIR/findings/",
     &kExploreHelp},
    {"view", cmd_view,
     "view CASE [--backend B] [--diff] [--frames N] [--screenshot OUT.png]\n      interactive "
     "window, reloads the case on save; keys 1-9 and 0 backend, D diff, Esc quit",
     &kViewHelp},
};

// A help text with {backends} replaced by the catalog's names, so it lists what exists,
// wrapped under the column where the placeholder stands.
std::string help_text(std::string text) {
  constexpr std::string_view kBackends = "{backends}";
  constexpr std::size_t kWidth = 96;
  const std::size_t at = text.find(kBackends);
  if (at == std::string::npos) return text;
  const std::size_t column = at - (text.rfind('\n', at) + 1);
  std::string list, line;
  const std::string names = known_backend_list();
  for (std::size_t start = 0; start < names.size();) {
    std::size_t end = names.find(", ", start);
    end = end == std::string::npos ? names.size() : end + 2;
    const std::string word = names.substr(start, end - start);
    if (!line.empty() && column + line.size() + word.size() > kWidth) {
      list += line.substr(0, line.find_last_not_of(' ') + 1) + "\n" + std::string(column, ' ');
      line.clear();
    }
    line += word;
    start = end;
  }
  text.replace(at, kBackends.size(), list + line);
  return text;
}

void print_usage(std::FILE* out) {
  std::fprintf(out,
               "glconform: conformance harness for OpenGL 2.1 fixed-function lighting\n\n"
               "usage: glconform <command> [options]\n\n");
  for (const Command& c : kCommands)
    std::fprintf(out, "  %.*s\n", static_cast<int>(c.usage.size()), c.usage.data());
  std::fprintf(out,
               "\n  --help       this text; glconform COMMAND --help: that command's options, "
               "defaults and exit codes\n  --version    print the version\n");
}

}  // namespace

int cli_main(int argc, char** argv) {
  if (argc < 2) {
    print_usage(stderr);
    return 2;
  }
  const std::string_view first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    print_usage(stdout);
    return 0;
  }
  if (first == "--version") {
    std::printf("glconform %s\n", GLC_VERSION);
    return 0;
  }
  Args args(argv + 2, argv + argc);
  const bool wants_help = std::any_of(
      args.begin(), args.end(), [](const std::string& a) { return a == "--help" || a == "-h"; });
  // The child of an isolated render when glconform-worker is not beside this program; not a
  // command for users, so not listed (harness/isolation/worker_request.h).
  if (first == "worker") {
    if (!wants_help) return worker_main(args);
    std::fputs(kWorkerHelp, stdout);
    return 0;
  }
  for (const Command& c : kCommands) {
    if (c.name != first) continue;
    if (wants_help) {
      std::fputs(help_text(*c.help).c_str(), stdout);
      return 0;
    }
    return c.run(args);
  }
  std::fprintf(stderr, "glconform: unknown command '%s' (try --help)\n", argv[1]);
  return 2;
}

}  // namespace glc
