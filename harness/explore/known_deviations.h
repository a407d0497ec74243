// The suite's recorded deviations (expect.known_deviations of cases/, docs/mesa-notes.md "Known
// deviations") as signatures, so a finding that is one of them is counted apart. Each record's
// case is minimized for its backend's pair with the explorer's own minimizer, once, when a
// finding on that pair first needs it; a finding is that deviation when its pair and kind are
// the record's, its state keys include every key the minimized record needs, and it needs at
// most two keys more. A record whose minimized case needs nothing but lighting (its deviation
// lives in the geometry) is not recognised this way: it would match every finding of its pair.
#pragma once

#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "harness/explore/minimizer.h"
#include "harness/explore/oracle.h"
#include "harness/explore/signature.h"

namespace glc {

struct KnownRecord {
  std::string case_name{};
  std::string case_path{};
  std::string backend{};
  std::string reason{};
  bool minimized = false;
  std::optional<Signature> signature{};  // nullopt: the case did not disagree here
};

class KnownDeviations {
 public:
  // Loads every case under `cases_dir` (none when empty or missing); records those with
  // known_deviations. `scratch` is a folder for the minimizer's files.
  KnownDeviations(const std::string& cases_dir, std::string scratch);

  // The record `signature` matches, as "CASE (BACKEND): reason", or empty. Thread-safe.
  std::string recognise(const Signature& signature, Oracle& oracle, const MinimizeLimits& limits);

  const std::vector<KnownRecord>& records() const { return records_; }

 private:
  std::mutex mutex_;
  std::string scratch_;
  std::vector<KnownRecord> records_;
};

}  // namespace glc
