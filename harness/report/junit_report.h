// JUnit XML as CI systems read it: one testsuite per backend pair, one testcase per case x
// comparison (classname = the case's folder), <failure> with the statistics, <error> for crash
// and timeout, <skipped> for not supported, skip and expected failures (pytest's xfail
// convention), and [[ATTACHMENT|path]] lines (absolute paths) for the heatmaps.
#pragma once

#include <string>

#include "harness/report/record.h"

namespace glc {

std::string junit_xml(const RunReport& report);

}  // namespace glc
