// The status of one case x comparison, ordered as piglit orders results (pass < warn < fail <
// timeout < crash) so that a regression reads old < new; not_supported and skip stand apart, as
// dEQP's NOT_SUPPORTED does.
#pragma once

namespace glc {

enum class Status {
  pass,
  expected_fail,    // a known deviation the case records, failing as recorded
  unexpected_pass,  // a known deviation that no longer fails: the record is stale
  fail,
  probe_fail,  // a pixel the case derives by hand from the spec is not what a backend drew
  timeout,
  crash,
  not_supported,  // the backend cannot run here (no driver, a `require` not met)
  skip,           // not run: filtered out or the run was interrupted
};

// "pass", "expected-fail", "unexpected-pass", "fail", "probe-fail", "timeout", "crash",
// "not-supported", "skip".
const char* status_name(Status status);

// Larger is worse; not_supported and skip rank below pass so they never hide a failure.
int severity(Status status);

// Whether this status makes `glconform run` exit 1 (docs/architecture.md "Command line").
bool fails_run(Status status);

inline constexpr Status kAllStatuses[] = {
    Status::pass,  Status::expected_fail, Status::unexpected_pass,
    Status::fail,  Status::probe_fail,    Status::timeout,
    Status::crash, Status::not_supported, Status::skip};

}  // namespace glc
