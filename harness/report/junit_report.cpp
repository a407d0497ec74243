#include "harness/report/junit_report.h"

#include <filesystem>
#include <map>

#include "harness/report/stats_text.h"
#include "harness/text/escape.h"

namespace glc {
namespace {

struct Tally {
  int tests = 0, failures = 0, errors = 0, skipped = 0;
  double seconds = 0;
  void add(const ComparisonRecord& r);
  std::string attributes() const;
};

void Tally::add(const ComparisonRecord& r) {
  ++tests;
  seconds += r.expected.seconds + r.actual.seconds + r.compare_seconds;
  switch (r.status) {
    case Status::fail:
    case Status::probe_fail:
    case Status::unexpected_pass:
      ++failures;
      break;
    case Status::crash:
    case Status::timeout:
      ++errors;
      break;
    case Status::not_supported:
    case Status::skip:
    case Status::expected_fail:
      ++skipped;
      break;
    case Status::pass:
      break;
  }
}

std::string Tally::attributes() const {
  return " tests=\"" + std::to_string(tests) + "\" failures=\"" + std::to_string(failures) +
         "\" errors=\"" + std::to_string(errors) + "\" skipped=\"" + std::to_string(skipped) +
         "\" time=\"" + number_text(seconds, 3) + "\"";
}

std::string element(const char* tag, const std::string& message, const std::string& body) {
  return std::string("      <") + tag + " message=\"" + xml_escape(message) + "\">" +
         xml_escape(body) + "</" + tag + ">\n";
}

std::string outcome(const ComparisonRecord& r) {
  switch (r.status) {
    case Status::pass:
      return {};
    case Status::expected_fail:
      return element("skipped", "expected failure: " + r.deviation_reason, r.message);
    case Status::unexpected_pass:
      return element("failure", "unexpected pass of a known deviation: " + r.deviation_reason,
                     r.message);
    case Status::fail:
    case Status::probe_fail:
      return element("failure", r.message, r.message);
    case Status::timeout:
    case Status::crash:
      return element("error", std::string(status_name(r.status)) + ": " + r.message, r.message);
    case Status::not_supported:
    case Status::skip:
      return element("skipped", std::string(status_name(r.status)) + ": " + r.message, "");
  }
  return {};
}

std::string system_out(const RunReport& report, const ComparisonRecord& r) {
  namespace fs = std::filesystem;
  std::string text = "case file: " + r.case_info.path + "\nexpected: " + r.expected.variant + " (" +
                     r.expected.renderer + ")\nactual: " + r.actual.variant + " (" +
                     r.actual.renderer + ")\n";
  for (const std::string* image : {&r.heatmap, &r.actual.image, &r.expected.image})
    if (!image->empty())
      text += "[[ATTACHMENT|" + fs::absolute(fs::path(report.out_dir) / *image).string() + "]]\n";
  return "      <system-out>" + xml_escape(text) + "</system-out>\n";
}

std::string testcase(const RunReport& report, const ComparisonRecord& r) {
  return "    <testcase classname=\"" + xml_escape(r.case_info.folder()) + "\" name=\"" +
         xml_escape(r.case_info.name + ": " + r.pair()) + "\" time=\"" +
         number_text(r.expected.seconds + r.actual.seconds + r.compare_seconds, 3) + "\">\n" +
         outcome(r) + system_out(report, r) + "    </testcase>\n";
}

}  // namespace

std::string junit_xml(const RunReport& report) {
  std::map<std::string, std::vector<const ComparisonRecord*>> by_pair;
  Tally all;
  for (const ComparisonRecord& r : report.records) {
    by_pair[r.pair()].push_back(&r);
    all.add(r);
  }
  std::string out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<testsuites name=\"glconform\"" +
                    all.attributes() + ">\n";
  for (const auto& [pair, records] : by_pair) {
    Tally t;
    std::string cases;
    for (const ComparisonRecord* r : records) {
      t.add(*r);
      cases += testcase(report, *r);
    }
    out += "  <testsuite name=\"" + xml_escape(pair) + "\"" + t.attributes() + ">\n" + cases +
           "  </testsuite>\n";
  }
  return out + "</testsuites>\n";
}

}  // namespace glc
