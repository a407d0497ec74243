// `glconform bench --sweep`: scene x shading x tessellation x precision x backend x image size,
// each point timed (median of `repeat` runs after a warm-up, wall and CPU, with the thread
// count) and measured against the ground truth of its scene (truth_error.h).
#pragma once

#include <cstdint>
#include <cstdio>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "harness/bench/bench_sweep.h"
#include "harness/bench/truth_error.h"

namespace glc {

// One way of shading: a backend and the shade_model of the case it renders. Precision is the
// reference's (double or float); every Mesa backend computes in float.
struct SweepMethod {
  std::string_view backend;    // a catalog name
  std::string_view shading;    // "flat", "gouraud" or "phong"
  std::string_view precision;  // "double" or "float"
  bool flat_case = false;      // renders the case with shade_model flat
  std::string label() const;   // "reference-float gouraud"
};

// Every method of the sweep, the reference's first.
const std::vector<SweepMethod>& sweep_methods();

struct SweepOptions {
  std::vector<std::string> scenes;      // empty: every sweep scene
  std::vector<int> slices{8, 32};       // tessellations (sweep_scenes.h)
  std::vector<int> sizes{128};          // square framebuffers
  std::vector<std::string> shadings;    // empty: flat, gouraud, phong
  std::vector<std::string> precisions;  // empty: double, float
  std::vector<std::string> backends;    // empty: every backend of sweep_methods()
  int repeat = 5;
  std::string out_dir = "bench";
};

struct SweepPoint {
  std::string scene;
  int slices = 0;
  int size = 0;
  SweepMethod method;
  long triangles = 0;
  int threads = 1;  // the renderer's: 1 for the reference and softpipe, llvmpipe's thread count
  int repeat = 0;
  std::optional<TimingSummary> wall;  // seconds; nullopt when the render failed
  // CPU seconds per render: the median of the timed runs for the reference (this process);
  // for Mesa the worker's whole CPU time over its warm-up and timed renders, start-up included,
  // divided by their number (the worker reports wall time only).
  std::optional<double> cpu;
  std::optional<RenderFailure> failure;
  // The time the sweep compares: for the reference, single-threaded in this process, the median
  // CPU time, which other processes on a shared machine do not inflate (on an idle core it is
  // the wall time); for Mesa, multi-threaded in a worker, the median wall time. Seconds;
  // precondition: the point rendered.
  double seconds() const { return in_process && cpu ? *cpu : wall->median; }
  bool in_process = false;
  TruthError error;
  std::string renderer;
};

// The methods `options` selects, in sweep_methods() order.
std::vector<SweepMethod> selected_methods(const SweepOptions& options);

// Writes the cases it renders under OUT/cases/sweep/ (so a point can be rendered again with
// `glconform render`). Progress goes to `progress`, one line per point. Throws
// std::runtime_error when a case or the ground truth cannot be made.
std::vector<SweepPoint> run_sweep(const SweepOptions& options, std::FILE* progress);

// 1 where the scene's meshes cover a pixel: the scene unlit, white on black, rendered by the
// double reference with llvmpipe's coverage rules.
std::vector<std::uint8_t> mesh_coverage(Scene scene);

// Triangles GL assembles from the scene's draws (spec 2.6.1).
long triangle_count(const Scene& scene);

}  // namespace glc
