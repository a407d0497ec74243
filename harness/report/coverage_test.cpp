// The coverage table counts each case once per feature, and the probed ones apart.
#include "harness/report/coverage.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

ComparisonRecord record(const std::string& name, std::vector<std::string> features, int probes) {
  ComparisonRecord r;
  r.case_info.name = name;
  r.case_info.features = std::move(features);
  r.case_info.probes = probes;
  return r;
}

TEST_CASE("coverage counts cases per feature once, and those with probes apart") {
  RunReport report;
  report.records = {record("a", {"lighting 2.14.1", "spot 2.14.1"}, 3),
                    record("a", {"lighting 2.14.1", "spot 2.14.1"}, 3),  // a second comparison
                    record("b", {"lighting 2.14.1"}, 0)};
  const std::vector<CoverageRow> rows = coverage_rows(report);
  REQUIRE(rows.size() == 2);
  CHECK(rows[0].feature == "lighting 2.14.1");
  CHECK(rows[0].cases == 2);
  CHECK(rows[0].probed_cases == 1);
  CHECK(rows[0].probes == 3);
  CHECK(rows[1].feature == "spot 2.14.1");
  CHECK(rows[1].cases == 1);
  CHECK(rows[1].probed_cases == 1);
}

}  // namespace
}  // namespace glc
