#include <yaml-cpp/yaml.h>
#include <catch2/catch.hpp>

#include "harness/report/feature_labels.h"
#include "harness/report/html_report.h"
#include "harness/report/json_report.h"
#include "harness/report/junit_report.h"
#include "harness/report/progress.h"
#include "harness/report/stats_text.h"
#include "harness/report/summary.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

ComparisonRecord record(const std::string& name, const std::string& actual, Status status,
                        int max_difference) {
  ComparisonRecord r;
  r.case_info.name = name;
  r.case_info.path = "cases/" + name + ".yaml";
  r.case_info.tags = {r.case_info.folder()};
  r.expected.variant = "reference";
  r.actual.variant = actual;
  r.status = status;
  r.compared = status == Status::pass || status == Status::fail;
  r.stats.max_difference = max_difference;
  r.stats.worst = {3,
                   7,
                   {10, 20, 30, 255},
                   {10, 20, static_cast<std::uint8_t>(30 + max_difference), 255},
                   max_difference};
  r.message = "message of " + name;
  if (r.compared) {
    r.heatmap = "images/" + name + "/heat.png";
    r.expected.image = "images/" + name + "/reference.png";
    r.actual.image = "images/" + name + "/" + actual + ".png";
  }
  return r;
}

RunReport sample() {
  RunReport report;
  report.out_dir = "/tmp/glc-report-test";
  report.complete = true;
  report.records = {record("spot/a", "osmesa", Status::pass, 1),
                    record("spot/b", "osmesa", Status::fail, 9),
                    record("light/c", "egl", Status::crash, 0),
                    record("light/d", "glsl-phong", Status::not_supported, 0)};
  return report;
}

std::size_t count(const std::string& text, const std::string& needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1))
    ++n;
  return n;
}

TEST_CASE("statuses order as piglit's, with not-supported and skip apart") {
  CHECK(severity(Status::pass) < severity(Status::expected_fail));
  CHECK(severity(Status::expected_fail) < severity(Status::fail));
  CHECK(severity(Status::fail) < severity(Status::timeout));
  CHECK(severity(Status::timeout) < severity(Status::crash));
  CHECK(severity(Status::not_supported) < severity(Status::pass));
  CHECK_FALSE(fails_run(Status::expected_fail));
  CHECK_FALSE(fails_run(Status::not_supported));
  CHECK(fails_run(Status::unexpected_pass));
  CHECK(fails_run(Status::crash));
}

TEST_CASE("escaping keeps JSON and XML well formed") {
  CHECK(json_string("a\"b\\c\n\x01") == "\"a\\\"b\\\\c\\n\\u0001\"");
  CHECK(xml_escape("<a href=\"x\">&'</a>") == "&lt;a href=&quot;x&quot;&gt;&amp;&#39;&lt;/a&gt;");
}

TEST_CASE("statistics text names the worst pixel in GL window coordinates") {
  CompareStats s;
  s.max_difference = 3;
  s.worst = {5, 2, {1, 2, 3, 4}, {1, 5, 3, 4}, 3};
  s.compared = 100;
  s.over_threshold = 2;
  s.failing = 2;
  const std::string t = stats_text(s, {1, 1});
  CHECK_THAT(t, Catch::Contains("max difference 3 LSB at (5, 2) (GL window coordinates, y up)"));
  CHECK_THAT(t, Catch::Contains("expected (1, 2, 3, 4), actual (1, 5, 3, 4)"));
  CHECK_THAT(t, Catch::Contains("2 of 100 pixels (2.00%) over threshold 1 LSB"));
}

TEST_CASE("results.json lists every record with status and counts") {
  const std::string json = results_json(sample());
  CHECK(count(json, "\"case\": ") == 4);
  CHECK_THAT(json, Catch::Contains("\"complete\": true"));
  CHECK_THAT(json, Catch::Contains("\"status\": \"crash\""));
  CHECK_THAT(json, Catch::Contains("\"stats\": null"));  // the crash was never compared
  // JSON is YAML 1.2: read it back as a consumer would.
  const YAML::Node doc = YAML::Load(json);
  CHECK(doc["counts"]["pass"].as<int>() == 1);
  CHECK(doc["counts"]["expected-fail"].as<int>() == 0);
  int with_worst_pixel = 0;
  for (const YAML::Node& r : doc["results"])
    if (r["stats"].IsMap() && r["stats"]["worst_pixel"]["x"].as<int>() == 3 &&
        r["stats"]["worst_pixel"]["y"].as<int>() == 7)
      ++with_worst_pixel;
  CHECK(with_worst_pixel >= 1);
}

TEST_CASE("JUnit has one testcase per comparison, classname the case folder") {
  const std::string xml = junit_xml(sample());
  CHECK(count(xml, "<testcase ") == 4);
  CHECK(count(xml, "<testsuite ") == 3);  // three backend pairs
  CHECK_THAT(xml, Catch::Contains("<testsuites name=\"glconform\" tests=\"4\" failures=\"1\" "
                                  "errors=\"1\" skipped=\"1\""));
  CHECK_THAT(xml, Catch::Contains("classname=\"spot\" name=\"spot/b: reference vs osmesa\""));
  CHECK_THAT(xml, Catch::Contains("<failure message=\"message of spot/b\">"));
  CHECK_THAT(xml, Catch::Contains("<error message=\"crash: message of light/c\">"));
  CHECK_THAT(xml, Catch::Contains("[[ATTACHMENT|/tmp/glc-report-test/images/spot/b/heat.png]]"));
}

TEST_CASE("JUnit reports expected failures as skipped and unexpected passes as failures") {
  RunReport report = sample();
  report.records[0].status = Status::expected_fail;
  report.records[0].deviation_reason = "back colour material";
  report.records[1].status = Status::unexpected_pass;
  report.records[1].deviation_reason = "stale record";
  const std::string xml = junit_xml(report);
  CHECK_THAT(xml, Catch::Contains("<skipped message=\"expected failure: back colour material\">"));
  CHECK_THAT(xml, Catch::Contains(
                      "<failure message=\"unexpected pass of a known deviation: stale record\">"));
  CHECK(report.any_run_failure());
}

TEST_CASE("the summary has one row per backend pair with the worst case") {
  const std::string table = summary_table(sample());
  CHECK_THAT(table, Catch::Contains("reference vs osmesa"));
  CHECK_THAT(table, Catch::Contains("spot/b (9 LSB)"));
  CHECK(count(table, "\n") == 4);  // header and three pairs
}

TEST_CASE("the HTML page puts failures first and has every row") {
  const RunReport report = sample();
  const auto order = failures_first(report);
  REQUIRE(order.size() == 4);
  CHECK(order[0]->status == Status::crash);
  CHECK(order[1]->status == Status::fail);
  CHECK(order[3]->status == Status::not_supported);
  const std::string html = report_html(report);
  CHECK(count(html, "<section class=\"row ") == 4);
  const std::size_t rows = html.find("<section");
  CHECK(html.find("light/c", rows) < html.find("spot/b", rows));
  CHECK(html.find("spot/b", rows) < html.find("spot/a", rows));
  CHECK_THAT(html, Catch::Contains("href=\"../"));   // case files linked relatively
  CHECK(html.find("http://") == std::string::npos);  // nothing fetched from a network
  CHECK(html.find("https://") == std::string::npos);
}

TEST_CASE("the HTML page percent-encodes every image and case link of an odd case name") {
  RunReport report = sample();
  report.records = {record("odd/a#b%41 c \xC3\xBC?", "osmesa", Status::fail, 2)};
  const std::string html = report_html(report);
  const std::string dir = "images/odd/a%23b%2541%20c%20%C3%BC%3F/";
  CHECK_THAT(html, Catch::Contains("src=\"" + dir + "reference.png\""));
  CHECK_THAT(html, Catch::Contains("src=\"" + dir + "osmesa.png\""));
  CHECK_THAT(html, Catch::Contains("src=\"" + dir + "heat.png\""));
  CHECK_THAT(html, Catch::Contains("data-expected=\"" + dir + "reference.png\""));
  CHECK_THAT(html, Catch::Contains("odd/a%23b%2541%20c%20%C3%BC%3F.yaml\""));  // the case link
  CHECK_THAT(html, Catch::Contains(">odd/a#b%41 c \xC3\xBC?</a>"));  // the text stays as it is
}

TEST_CASE("a report file or image that could not be written fails the run and says so") {
  RunReport report = sample();
  report.records = {record("spot/a", "osmesa", Status::pass, 1)};
  CHECK_FALSE(report.any_run_failure());
  report.unwritten = {{"/tmp/r/images/spot/a/heat.png",
                       "/tmp/r/images/spot/a/heat.png: not written: write failed after 0 of "
                       "90 bytes: File too large"}};
  CHECK(report.any_run_failure());
  CHECK_THAT(report_html(report), Catch::Contains("1 file of this report could not be written"));
}

TEST_CASE("feature labels carry the spec sections") {
  Features f;
  f.lighting = true;
  f.enabled_lights = 0b101;
  f.spot_lights = 0b100;
  f.flat = true;
  const auto labels = feature_labels(f);
  CHECK(labels ==
        std::vector<std::string>{"lighting 2.14.1", "lights 0,2", "spot 2.14.1", "flat 2.14.7"});
}

TEST_CASE("the progress line estimates the remaining time from the finished cases") {
  CHECK(Progress::line(2, 10, 4.0) == "[ 2/10]  20% elapsed 0:04 ETA 0:16");
  CHECK(Progress::line(0, 5, 0.0) == "[0/5]   0% elapsed 0:00 ETA ?");
}

}  // namespace
}  // namespace glc
