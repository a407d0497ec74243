#include "harness/case/yaml_reader.h"

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include <yaml-cpp/eventhandler.h>

#include "harness/case/load_case.h"
#include "harness/case/work_limits.h"
#include "harness/text/utf8.h"

namespace glc {
namespace {

[[noreturn]] void fail(const std::string& path, const YAML::Mark& mark, const std::string& what) {
  throw CaseError(path, mark.line + 1, mark.column + 1, what);
}

// Walks the parser's events keeping, for every open mapping, the keys seen so far.
class DuplicateKeyFinder : public YAML::EventHandler {
 public:
  explicit DuplicateKeyFinder(const std::string& path) : path_(path) {}

  const YAML::Mark& document_start() const { return document_start_; }

  void OnDocumentStart(const YAML::Mark& mark) override { document_start_ = mark; }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnAlias(const YAML::Mark& mark, YAML::anchor_t) override { node(mark, nullptr); }
  void OnScalar(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                const std::string& value) override {
    node(mark, &value);
  }
  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    node(mark, nullptr);
    open(mark, false);
  }
  void OnSequenceEnd() override { open_.pop_back(); }
  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    node(mark, nullptr);
    open(mark, true);
  }
  void OnMapEnd() override { open_.pop_back(); }

 private:
  struct Frame {
    bool mapping;
    bool expecting_key = true;
    std::set<std::string> keys;
  };

  // yaml-cpp's own guard stops deep nesting with the message "bad file"; a case nests a few
  // levels, so past kMaxYamlDepth the case is refused here, saying why.
  void open(const YAML::Mark& mark, bool mapping) {
    if (open_.size() >= static_cast<std::size_t>(kMaxYamlDepth))
      fail(path_, mark,
           "lists and mappings nest more than " + std::to_string(kMaxYamlDepth) +
               " levels deep here; a case nests at most a few (cases/README.md \"Limits\")");
    open_.push_back(Frame{mapping, true, {}});
  }

  // Every node event: inside a mapping, nodes alternate key, value.
  void node(const YAML::Mark& mark, const std::string* scalar) {
    if (open_.empty() || !open_.back().mapping) return;
    Frame& f = open_.back();
    if (f.expecting_key && scalar && !f.keys.insert(*scalar).second)
      fail(path_, mark, "duplicate key '" + *scalar + "' (YAML keeps only one; remove the other)");
    f.expecting_key = !f.expecting_key;
  }

  const std::string& path_;
  std::vector<Frame> open_;
  YAML::Mark document_start_;
};

void check_events(const std::string& text, const std::string& path) {
  std::istringstream in(text);
  YAML::Parser parser(in);
  DuplicateKeyFinder finder(path);
  parser.HandleNextDocument(finder);
  if (parser.HandleNextDocument(finder))
    fail(path, finder.document_start(), "a case file holds one YAML document, found a second");
}

// yaml-cpp's terse messages, with what usually causes them.
const std::map<std::string, std::string>& syntax_hints() {
  static const std::map<std::string, std::string> hints = {
      {"illegal map value", "check this line's indentation against the key above it"},
      {"end of sequence flow not found", "a '[' list is not closed with ']'"},
      {"end of map flow not found", "a '{' mapping is not closed with '}'"},
      {"illegal tab when looking for indentation", "YAML indents with spaces, never tabs"},
  };
  return hints;
}

// YAML forbids tabs in indentation (YAML 1.2.2, 6.1), but yaml-cpp reports them as whatever
// it trips over next; name the first such tab at or before the error's line instead.
std::optional<YAML::Mark> indentation_tab(const std::string& text, int last_line) {
  std::istringstream lines(text);
  std::string line;
  for (int n = 0; n <= last_line && std::getline(lines, line); ++n) {
    const std::size_t first = line.find_first_not_of(" \t");
    const std::size_t tab = line.find('\t');
    if (tab != std::string::npos && (first == std::string::npos || tab < first)) {
      YAML::Mark mark;
      mark.line = n;
      mark.column = static_cast<int>(tab);
      return mark;
    }
  }
  return std::nullopt;
}

[[noreturn]] void syntax_error(const std::string& text, const std::string& path,
                               const YAML::ParserException& e) {
  if (const auto tab = indentation_tab(text, e.mark.line))
    fail(path, *tab, "YAML syntax error: a tab in indentation (YAML indents with spaces only)");
  // YAML 1.2.2 7.4 limits an implicit key to 1024 characters; yaml-cpp stops past it with a
  // message about indentation.
  if (e.msg == "illegal map value" && e.mark.column >= 1024)
    fail(path, e.mark,
         "YAML syntax error: a key longer than 1024 characters (YAML's limit for a key without "
         "'? ')");
  const auto hint = syntax_hints().find(e.msg);
  const std::string why = hint == syntax_hints().end() ? "" : " (" + hint->second + ")";
  fail(path, e.mark, "YAML syntax error: " + e.msg + why);
}

// A byte position as CaseError's 1-based line and column, both counted in bytes as yaml-cpp's
// marks are.
[[noreturn]] void fail_at_byte(const std::string& text, const std::string& path, std::size_t at,
                               const std::string& what) {
  const std::size_t newline = at == 0 ? std::string::npos : text.rfind('\n', at - 1);
  const std::size_t line_start = newline == std::string::npos ? 0 : newline + 1;
  const int line = 1 + static_cast<int>(std::count(text.begin(), text.begin() + at, '\n'));
  throw CaseError(path, line, static_cast<int>(at - line_start) + 1, what);
}

// YAML 1.2.2 5.1: a stream holds printable characters only: tab, LF, CR, U+0020..U+007E, U+0085,
// U+00A0..U+D7FF, U+E000..U+FFFD, U+10000.. (yaml-cpp lets a raw NUL or ESC through into the
// text). The first other one's byte position; the text is valid UTF-8.
std::optional<std::size_t> first_unprintable(const std::string& text, char32_t& code_point) {
  for (std::size_t i = 0; i < text.size();) {
    const std::size_t n = utf8_sequence_length(text, i, code_point);
    const char32_t c = code_point;
    const bool printable = c == 0x09 || c == 0x0A || c == 0x0D || (c >= 0x20 && c <= 0x7E) ||
                           c == 0x85 || (c >= 0xA0 && c <= 0xD7FF) ||
                           (c >= 0xE000 && c <= 0xFFFD) || c >= 0x10000;
    if (!printable) return i;
    i += n;
  }
  return std::nullopt;
}

}  // namespace

YAML::Node parse_case_yaml(const std::string& text, const std::string& path) {
  // YAML 1.2 streams are Unicode; a Latin-1 byte would reach every report, and JSON readers
  // refuse such a results.json. The position is counted in bytes, as yaml-cpp's marks are.
  if (const std::optional<std::size_t> at = first_invalid_utf8(text)) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "\\x%02X", static_cast<unsigned char>(text[*at]));
    fail_at_byte(text, path, *at,
                 std::string("the byte ") + byte +
                     " is not UTF-8; a case file is UTF-8 text (re-save it as UTF-8)");
  }
  char32_t c = 0;
  if (const std::optional<std::size_t> at = first_unprintable(text, c)) {
    char name[16];
    std::snprintf(name, sizeof name, "U+%04X", static_cast<unsigned>(c));
    fail_at_byte(text, path, *at,
                 std::string("the control character ") + name +
                     " may not appear in YAML text (YAML 1.2.2 5.1); write it as an escape in "
                     "a double-quoted string, e.g. \"\\t\"");
  }
  try {
    check_events(text, path);
    return YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    syntax_error(text, path, e);
  }
}

YAML::Node read_case_yaml(const std::string& path) {
  // Only a regular file of bounded size: a FIFO would block forever and /dev/zero never ends.
  std::error_code ec;
  const std::filesystem::file_status status = std::filesystem::status(path, ec);
  if (!ec && std::filesystem::exists(status) && !std::filesystem::is_regular_file(status))
    throw CaseError(
        path, 1, 1,
        std::string("not a regular file (") +
            (std::filesystem::is_directory(status) ? "a directory" : "a device or FIFO") +
            "); a case is a YAML file");
  if (!ec && std::filesystem::exists(status)) {
    const std::uintmax_t size = std::filesystem::file_size(path, ec);
    if (!ec && size > kMaxCaseFileBytes)
      throw CaseError(path, 1, 1,
                      "the file is " + std::to_string(size) + " bytes; a case may have at most " +
                          std::to_string(kMaxCaseFileBytes) + " (4 MiB)");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw CaseError(path, 1, 1, std::string("cannot read the case: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  return parse_case_yaml(text.str(), path);
}

}  // namespace glc
