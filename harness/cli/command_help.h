// What `glconform COMMAND --help` prints (command_help.cpp), one text per subcommand.
#pragma once

namespace glc {

extern const char* const kRunHelp;
extern const char* const kMergeHelp;
extern const char* const kRenderHelp;
extern const char* const kDiffHelp;
extern const char* const kGoldensHelp;
extern const char* const kGradeHelp;
extern const char* const kBenchHelp;
extern const char* const kStabilityHelp;
extern const char* const kCoverageHelp;
extern const char* const kExploreHelp;
extern const char* const kViewHelp;
extern const char* const kWorkerHelp;

}  // namespace glc
