// glconform's command line (docs/architecture.md "Command line"): one table of subcommands, one
// file each.
#pragma once

#include <string>
#include <vector>

namespace glc {

using Args = std::vector<std::string>;  // the arguments after the subcommand's name

int cli_main(int argc, char** argv);

// One per subcommand, each in cmd_<name>.cpp. Exit codes as docs/architecture.md's table says.
int cmd_run(const Args& args);
int cmd_merge(const Args& args);
int cmd_render(const Args& args);
int cmd_diff(const Args& args);
int cmd_goldens(const Args& args);
int cmd_grade(const Args& args);
int cmd_bench(const Args& args);
int cmd_stability(const Args& args);
int cmd_coverage(const Args& args);
int cmd_explore(const Args& args);
int cmd_view(const Args& args);

}  // namespace glc
