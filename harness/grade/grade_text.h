// How grades read in class.csv, index.html and the terminal: one wording everywhere.
#pragma once

#include <string>

namespace glc {

// "3", "2.5", "1.33": at most two decimals, no trailing zeros.
std::string points_text(double points);

// "66.7": one decimal.
std::string percent_text(double percent);

}  // namespace glc
