// What the sweep reports besides the timings themselves: the summary of the timed renders, and
// which reference each backend's accuracy is measured against.
#include "harness/bench/bench_sweep.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

TEST_CASE("bench's summary is the median, min and max of the timed renders") {
  const TimingSummary odd = summarize({0.3, 0.1, 0.2});
  CHECK(odd.median == 0.2);
  CHECK(odd.min == 0.1);
  CHECK(odd.max == 0.3);
  const TimingSummary even = summarize({0.4, 0.1, 0.2, 0.3});
  CHECK(even.median == Approx(0.25));
  CHECK(even.min == 0.1);
  CHECK(even.max == 0.4);
}

TEST_CASE("bench measures each backend against the double reference of its shading") {
  CHECK(accuracy_reference_for("reference").label() == "reference");
  CHECK(accuracy_reference_for("reference-float").label() == "reference");
  CHECK(accuracy_reference_for("osmesa").label() == "reference");
  CHECK(accuracy_reference_for("egl").label() == "reference");
  CHECK(accuracy_reference_for("glsl-gouraud").label() == "reference");
  CHECK(accuracy_reference_for("osmesa-softpipe").label() == "reference[softpipe]");
  CHECK(accuracy_reference_for("reference-phong").label() == "reference-phong");
  CHECK(accuracy_reference_for("reference-phong-float").label() == "reference-phong");
  CHECK(accuracy_reference_for("glsl-phong").label() == "reference-phong");
}

}  // namespace
}  // namespace glc
