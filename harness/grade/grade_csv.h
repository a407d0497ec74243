// DIR/class.csv (RFC 4180): one row per student, sorted by student id: student, points,
// max_points, percent, status, then per rubric item "<case>" (pass or fail: the comparer's
// verdict), "<case> max LSB" (the largest per-channel difference, empty without an image),
// "<case> points" (what the item earned under its credit rule, partial credit included) and
// "<case> diagnosis" (the mistakes diagnosis.h named, space-separated), then note (why the
// status is not graded).
#pragma once

#include <string>
#include <vector>

#include "harness/grade/grade_rubric.h"
#include "harness/grade/grade_student.h"

namespace glc {

std::string class_csv(const Rubric& rubric, const std::vector<StudentGrade>& grades);

// The column names class_csv writes for the rubric.
std::vector<std::string> class_csv_header(const Rubric& rubric);

// The records of an RFC 4180 text: fields split on commas outside quotes, "" inside quotes a
// quote, lines ending in CRLF or LF.
std::vector<std::vector<std::string>> parse_csv(const std::string& text);

// A field quoted when it holds a comma, a quote or a line break, quotes doubled (RFC 4180),
// and a leading = + - @ tab or CR made text with a ' so no spreadsheet runs it as a formula.
std::string csv_field(const std::string& text);

}  // namespace glc
