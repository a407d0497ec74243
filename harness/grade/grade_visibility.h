// Who sees a graded item (examples/grading/README.md "Visibility"): Gradescope's four settings
// of a test, `visible`, `hidden`, `after_due_date` and `after_published`, which go into each
// Gradescope test as they are. A `hidden` item shows no case, image or number in any file a
// student is given (the student's report and results.json), only its name, and that only where
// the rubric says `show_hidden_names: true`; the other three show everything in those files,
// Gradescope itself holding the test back until the due date or publication.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace glc {

enum class Visibility { visible, hidden, after_due_date, after_published };

const char* visibility_name(Visibility visibility);  // "after_due_date", ...

// The names in rubric order of the allowed values: visible, hidden, after_due_date, ...
const std::vector<std::string>& visibility_names();

std::optional<Visibility> parse_visibility(const std::string& name);

// Whether the student's files may show the item's case, images and numbers.
inline bool shows_details(Visibility visibility) {
  return visibility != Visibility::hidden;
}

}  // namespace glc
