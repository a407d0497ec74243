// The report page's style sheet and script, inlined into report.html so that it is one file.
#pragma once

namespace glc {

extern const char* const kReportCss;
extern const char* const kReportScript;

}  // namespace glc
