#include "harness/grade/grade_text.h"

#include <cstdio>

namespace glc {

std::string points_text(double points) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.2f", points);
  std::string text = buf;
  while (text.back() == '0') text.pop_back();
  if (text.back() == '.') text.pop_back();
  return text == "-0" ? "0" : text;
}

std::string percent_text(double percent) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", percent);
  return buf;
}

}  // namespace glc
