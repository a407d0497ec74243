#include <cstdio>

#include "harness/case/key_spec.h"
#include "harness/case/validate.h"
#include "harness/text/numbers.h"

namespace glc {

bool Range::contains(double v) const {
  if (also && v == *also) return true;
  if (min && (exclusive_min ? v <= *min : v < *min)) return false;
  if (max && (exclusive_max ? v >= *max : v > *max)) return false;
  return true;
}

std::string Range::describe() const {
  std::string text;
  if (min && max) {
    text = std::string("in ") + (exclusive_min ? "(" : "[") + format_number(*min) + ", " +
           format_number(*max) + (exclusive_max ? ")" : "]");
  } else if (min) {
    text = (exclusive_min ? "> " : ">= ") + format_number(*min);
  } else if (max) {
    text = (exclusive_max ? "< " : "<= ") + format_number(*max);
  }
  if (also) text += " or " + format_number(*also);
  return text;
}

}  // namespace glc
