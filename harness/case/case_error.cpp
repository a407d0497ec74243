#include "harness/case/load_case.h"
#include "harness/text/escape.h"

namespace glc {

namespace {
std::string located(const std::string& file, int line, int column, const std::string& text) {
  return printable(file) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " +
         printable(text);
}
}  // namespace

CaseError::CaseError(std::string f, int l, int c, std::string m)
    : std::runtime_error(located(f, l, c, m)),
      file(std::move(f)),
      line(l),
      column(c),
      message(printable(m)) {}

std::string CaseWarning::to_string() const {
  return located(file, line, column, "warning: " + message);
}

}  // namespace glc
