// DIR/report.html: one static page with no network access and no external script or style.
// Summary at the top, then one row per case x comparison, failures first: expected, actual and
// heatmap side by side (PNG files beside the page), a flicker toggle between expected and
// actual, click to zoom at an integer scale with pixelated rendering, the statistics and the
// worst pixel's values. The page's script marks <body data-report="ready"> once it has wired
// every row, and data-report="error: ..." if any script error occurs, so a headless browser
// can check it; after the load event, data-broken-images counts images that failed to decode.
#pragma once

#include <string>
#include <vector>

#include "harness/report/record.h"

namespace glc {

std::string report_html(const RunReport& report);

// The records in the order the page shows them: worst status first, then largest max
// difference, then case name and pair.
std::vector<const ComparisonRecord*> failures_first(const RunReport& report);

}  // namespace glc
