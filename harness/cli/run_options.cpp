#include "harness/cli/run_options.h"

#include <stdexcept>

namespace glc {
namespace {

int parse_positive(const std::string& option, const std::string& text) {
  std::size_t used = 0;
  int value = 0;
  try {
    value = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value < 1)
    throw std::invalid_argument(option + " must be a whole number >= 1, got '" + text + "'");
  return value;
}

std::vector<std::string> split_commas(const std::string& text) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = text.find(',', start);
    const std::string item = text.substr(start, comma - start);
    if (!item.empty()) out.push_back(item);
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return out;
}

void parse_shard(const std::string& text, RunSelection& s) {
  const std::size_t slash = text.find('/');
  if (slash == std::string::npos)
    throw std::invalid_argument("--shard must be I/N (e.g. 2/4), got '" + text + "'");
  s.shard_index = parse_positive("--shard I", text.substr(0, slash));
  s.shard_count = parse_positive("--shard N", text.substr(slash + 1));
}

}  // namespace

RunOptions parse_run_options(const Args& args) {
  RunOptions o;
  std::vector<std::string> paths;
  for (std::size_t i = 0; i < args.size(); ++i) {
    if (!args[i].starts_with("-")) {
      paths.push_back(args[i]);
      continue;
    }
    // Accept "--opt value", "--opt=value" and "-jN", as make and ctest users type them.
    std::string a = args[i], v;
    if (const std::size_t eq = a.find('='); a.starts_with("--") && eq != std::string::npos) {
      v = a.substr(eq + 1);
      a.resize(eq);
    } else if (a.starts_with("-j") && a.size() > 2) {
      v = a.substr(2);
      a = "-j";
    } else if (i + 1 == args.size()) {
      throw std::invalid_argument(a + " needs a value");
    } else {
      v = args[++i];
    }
    if (a == "--backends")
      o.selection.backends = split_commas(v);
    else if (a == "--out")
      o.runner.out_dir = v;
    else if (a == "--junit")
      o.runner.junit = v;
    else if (a == "-j" || a == "--jobs")
      o.runner.jobs = parse_positive(a, v);
    else if (a == "--shard")
      parse_shard(v, o.selection);
    else if (a == "--filter")
      o.selection.filter = v;
    else if (a == "--cases-root")
      o.selection.cases_root = v;
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (!paths.empty()) o.selection.paths = paths;
  return o;
}

}  // namespace glc
