// The current time as reports write it: ISO 8601 in UTC, "2026-12-14T05:20:50Z".
#pragma once

#include <string>

namespace glc {

std::string utc_now();

}  // namespace glc
