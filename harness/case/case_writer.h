// Writing cases: a case as an ordered tree of YAML values (CaseNode), the YAML text of a tree,
// and the tree of a case file read back. The loader (load_case.h) is the only judge of what a
// tree means; a program that makes or edits cases (glconform explore) builds a tree, writes it
// with write_case_yaml and loads the file like any other case (docs/case-format.md).
#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace glc {

// One YAML value: a scalar (kept as the text written), a sequence or a mapping whose keys keep
// their order. `flow` writes a sequence or mapping on one line ([1, 2] or {a: 1}).
struct CaseNode {
  enum class Type { scalar, sequence, mapping };
  Type type = Type::scalar;
  std::string text{};             // a scalar's text, written as is (number(), text() make it safe)
  bool quoted = false;            // a scalar written as a double-quoted string
  std::vector<CaseNode> items{};  // a sequence's items
  std::vector<std::pair<std::string, CaseNode>> entries{};  // a mapping's entries, in order
  bool flow = false;

  static CaseNode number(double value);  // the shortest text that reads back as the same double
  static CaseNode integer(long value);
  static CaseNode boolean(bool value);
  static CaseNode word(std::string_view value);    // a plain scalar: an enumeration value
  static CaseNode string(std::string_view value);  // a double-quoted string (any text)
  static CaseNode numbers(const std::vector<double>& values);  // a flow sequence of numbers
  static CaseNode sequence(bool flow = false);
  static CaseNode mapping(bool flow = false);

  bool is_mapping() const { return type == Type::mapping; }
  bool is_sequence() const { return type == Type::sequence; }
  bool is_scalar() const { return type == Type::scalar; }

  // Mapping access: the value of `key`, or nullptr.
  CaseNode* find(std::string_view key);
  const CaseNode* find(std::string_view key) const;
  // Sets `key` (appended when new, replaced in place otherwise); returns the value.
  CaseNode& set(std::string_view key, CaseNode value);
  // Removes `key`; returns whether it was there.
  bool erase(std::string_view key);
  CaseNode& push(CaseNode value);  // appends to a sequence
  bool operator==(const CaseNode&) const = default;
};

// The shortest decimal text of `value` that reads back as the same double ("0.5", "1e-05").
std::string format_case_number(double value);

// The YAML text of a case: `header` first, each of its lines as a comment, then the tree.
std::string write_case_yaml(const CaseNode& root, std::string_view header = {});

// The tree of a YAML text (scalars keep their text; comments are not kept). Throws
// std::runtime_error for text that is no YAML.
CaseNode read_case_tree(const std::string& yaml_text);

}  // namespace glc
