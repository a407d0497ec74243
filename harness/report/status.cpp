#include "harness/report/status.h"

namespace glc {

const char* status_name(Status s) {
  switch (s) {
    case Status::pass:
      return "pass";
    case Status::expected_fail:
      return "expected-fail";
    case Status::unexpected_pass:
      return "unexpected-pass";
    case Status::fail:
      return "fail";
    case Status::probe_fail:
      return "probe-fail";
    case Status::timeout:
      return "timeout";
    case Status::crash:
      return "crash";
    case Status::not_supported:
      return "not-supported";
    case Status::skip:
      return "skip";
  }
  return "?";
}

int severity(Status s) {
  switch (s) {
    case Status::skip:
      return -2;
    case Status::not_supported:
      return -1;
    case Status::pass:
      return 0;
    case Status::expected_fail:
      return 1;
    case Status::unexpected_pass:
      return 2;
    case Status::fail:
      return 3;
    case Status::probe_fail:  // the image is wrong where the spec fixes its value
      return 4;
    case Status::timeout:
      return 5;
    case Status::crash:
      return 6;
  }
  return 0;
}

bool fails_run(Status s) {
  return severity(s) >= severity(Status::unexpected_pass);
}

}  // namespace glc
