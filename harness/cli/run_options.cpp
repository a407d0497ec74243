#include "harness/cli/run_options.h"

#include <stdexcept>

#include "harness/cli/option_tokens.h"

namespace glc {
RunOptions parse_run_options(const Args& args) {
  RunOptions o;
  std::vector<std::string> paths;
  for (const auto& [positional, a, v] : tokenize_options(args)) {
    if (positional) {
      paths.push_back(v);
      continue;
    }
    if (a == "--backends")
      o.selection.backends = split_commas(v);
    else if (a == "--out")
      o.runner.out_dir = v;
    else if (a == "--junit")
      o.runner.junit = v;
    else if (a == "-j" || a == "--jobs")
      o.runner.jobs = parse_positive_int(a, v);
    else if (a == "--shard") {
      const ShardOption shard = parse_shard("--shard", v);
      o.selection.shard_index = shard.index;
      o.selection.shard_count = shard.count;
    } else if (a == "--filter")
      o.selection.filter = v;
    else if (a == "--cases-root")
      o.selection.cases_root = v;
    else
      throw std::invalid_argument("unknown option '" + a + "'");
  }
  if (!paths.empty()) o.selection.paths = paths;
  o.runner.shard = {o.selection.shard_index, o.selection.shard_count};
  o.runner.selection = SelectionInfo{o.selection.paths, o.selection.cases_root,
                                     o.selection.backends, o.selection.filter};
  return o;
}

}  // namespace glc
