#include "harness/bench/sweep_run.h"

#include <sys/resource.h>

#include <algorithm>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <map>
#include <stdexcept>
#include <thread>

#include "ground_truth/ground_truth_render.h"
#include "harness/backends/catalog.h"
#include "harness/bench/sweep_scenes.h"
#include "harness/case/load_case.h"
#include "harness/isolation/isolated_render.h"
#include "harness/isolation/render_info.h"
#include "harness/report/atomic_file.h"

namespace glc {
namespace {

double seconds_of(clockid_t clock) {
  timespec ts{};
  clock_gettime(clock, &ts);
  return static_cast<double>(ts.tv_sec) + static_cast<double>(ts.tv_nsec) * 1e-9;
}

double children_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_CHILDREN, &u);
  const auto s = [](const timeval& t) {
    return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6;
  };
  return s(u.ru_utime) + s(u.ru_stime);
}

// llvmpipe starts one rasterizer thread per CPU unless LP_NUM_THREADS says otherwise
// (docs/mesa-notes.md); softpipe and the reference render on the calling thread.
int threads_of(std::string_view backend) {
  if (backend.starts_with("reference") || backend == "osmesa-softpipe") return 1;
  if (const char* env = std::getenv("LP_NUM_THREADS")) return std::max(1, std::atoi(env));
  return static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
}

bool selected(const std::vector<std::string>& filter, std::string_view value) {
  return filter.empty() || std::find(filter.begin(), filter.end(), value) != filter.end();
}

}  // namespace

std::vector<std::uint8_t> mesh_coverage(Scene scene) {
  scene.clear_color = {0, 0, 0, 0};
  for (Draw& d : scene.draws) {
    d.state.enable.lighting = false;
    for (Vertex& v : d.vertices) v.color = {1, 1, 1, 1};
  }
  RenderResult r = make_backend("reference")->render(scene);
  if (r.failure) throw std::runtime_error("coverage render: " + r.failure->message);
  std::vector<std::uint8_t> covered(static_cast<std::size_t>(scene.width) * scene.height);
  for (std::size_t i = 0; i < covered.size(); ++i) covered[i] = r.image->rgba8[4 * i] == 255;
  return covered;
}

namespace {

struct Timed {
  TimedRender render;
  std::vector<double> cpu;  // per run, the reference's
  std::optional<double> cpu_average;
};

Timed time_in_process(const std::string& backend, const Scene& scene, int repeat) {
  Timed t;
  std::unique_ptr<Backend> b = make_backend(backend);
  for (int i = 0; i <= repeat; ++i) {
    const double wall0 = seconds_of(CLOCK_MONOTONIC), cpu0 = seconds_of(CLOCK_PROCESS_CPUTIME_ID);
    RenderResult r = b->render(scene);
    const double wall = seconds_of(CLOCK_MONOTONIC) - wall0;
    const double cpu = seconds_of(CLOCK_PROCESS_CPUTIME_ID) - cpu0;
    if (r.failure) {
      t.render.failure = r.failure;
      return t;
    }
    t.render.renderer = r.renderer;
    if (i == 0) continue;  // the warm-up
    t.render.seconds.push_back(wall);
    t.cpu.push_back(cpu);
    if (i == repeat) t.render.image = std::move(r.image);
  }
  return t;
}

Timed time_method(const LoadedCase& loaded, const std::string& backend, int size, int repeat) {
  if (std::optional<std::string> why =
          cannot_render(backend, loaded.expect.reference_only, loaded.expect.require)) {
    Timed refused;
    refused.render.failure = RenderFailure{RenderFailure::Kind::not_supported, *why};
    return refused;
  }
  if (!needs_isolation(backend)) return time_in_process(backend, loaded.scene, repeat);
  Timed t;
  const double cpu0 = children_cpu_seconds();
  t.render = time_isolated(loaded.path, backend, repeat, FramebufferSize{size, size});
  const double cpu = children_cpu_seconds() - cpu0;
  if (cpu > 0) t.cpu_average = cpu / (repeat + 1);
  return t;
}

long triangles_of(const Draw& d) {
  const long n = static_cast<long>(d.vertices.size());
  switch (d.primitive) {
    case Primitive::triangles:
      return n / 3;
    case Primitive::triangle_strip:
    case Primitive::triangle_fan:
    case Primitive::polygon:
      return std::max(0L, n - 2);
    case Primitive::quads:
      return n / 4 * 2;
    case Primitive::quad_strip:
      return std::max(0L, n / 2 - 1) * 2;
  }
  return 0;
}

void print_point(std::FILE* out, const SweepPoint& p) {
  if (p.failure)
    std::fprintf(out, "sweep: %s %d %dpx %s: %s: %s\n", p.scene.c_str(), p.slices, p.size,
                 p.method.label().c_str(), failure_kind_name(p.failure->kind),
                 p.failure->message.c_str());
  else
    std::fprintf(out, "sweep: %s %d %dpx %s: %.3f ms, rmse %.2f LSB, max %.1f LSB\n",
                 p.scene.c_str(), p.slices, p.size, p.method.label().c_str(), p.wall->median * 1000,
                 p.error.rmse_lsb, p.error.max_lsb);
  std::fflush(out);
}

}  // namespace

std::string SweepMethod::label() const {
  return std::string(backend) + " " + std::string(shading);
}

const std::vector<SweepMethod>& sweep_methods() {
  static const std::vector<SweepMethod> methods = {
      {"reference", "flat", "double", true},
      {"reference", "gouraud", "double", false},
      {"reference-phong", "phong", "double", false},
      {"reference-float", "flat", "float", true},
      {"reference-float", "gouraud", "float", false},
      {"reference-phong-float", "phong", "float", false},
      {"osmesa", "flat", "float", true},
      {"osmesa", "gouraud", "float", false},
      {"osmesa-softpipe", "flat", "float", true},
      {"osmesa-softpipe", "gouraud", "float", false},
      {"glsl-gouraud", "gouraud", "float", false},
      {"glsl-phong", "phong", "float", false},
  };
  return methods;
}

std::vector<SweepMethod> selected_methods(const SweepOptions& o) {
  std::vector<SweepMethod> out;
  for (const SweepMethod& m : sweep_methods())
    if (selected(o.shadings, m.shading) && selected(o.precisions, m.precision) &&
        selected(o.backends, m.backend))
      out.push_back(m);
  return out;
}

long triangle_count(const Scene& scene) {
  long n = 0;
  for (const Draw& d : scene.draws) n += triangles_of(d);
  return n;
}

std::vector<SweepPoint> run_sweep(const SweepOptions& options, std::FILE* progress) {
  const std::string root = options.out_dir + "/cases";
  std::vector<std::string> scenes = options.scenes;
  if (scenes.empty())
    for (const SweepScene& s : sweep_scenes()) scenes.emplace_back(s.name);
  const std::vector<SweepMethod> methods = selected_methods(options);
  std::vector<SweepPoint> points;
  for (const std::string& scene_name : scenes) {
    const SweepScene& scene = sweep_scene(scene_name);
    for (int size : options.sizes) {
      std::optional<GroundTruth> truth;
      for (int slices : options.slices) {
        std::map<bool, LoadedCase> cases;  // by flat_case
        for (bool flat : {false, true}) {
          const std::string name = "sweep/" + scene_name + "_" + std::to_string(slices) + "_" +
                                   (flat ? "flat" : "smooth") + "_" + std::to_string(size);
          const std::string path = root + "/" + name + ".yaml";
          write_file_atomically(path, scene.case_yaml(slices, flat, size));
          cases.emplace(flat, load_case(path, root, backend_vocabulary()));
        }
        const Scene& smooth = cases.at(false).scene;
        // The truth depends on the scene's state and matrices only, not on its tessellation.
        if (!truth) truth = render_ground_truth(smooth, smooth.draws.front(), scene.surface);
        const std::vector<std::uint8_t> covered = mesh_coverage(smooth);
        for (const SweepMethod& m : methods) {
          const LoadedCase& c = cases.at(m.flat_case);
          SweepPoint p;
          p.scene = scene_name;
          p.slices = slices;
          p.size = size;
          p.method = m;
          p.triangles = triangle_count(c.scene);
          p.threads = threads_of(m.backend);
          p.repeat = options.repeat;
          p.in_process = !needs_isolation(std::string(m.backend));
          Timed t = time_method(c, std::string(m.backend), size, options.repeat);
          if (t.render.failure) {
            p.failure = t.render.failure;
          } else {
            p.wall = summarize(t.render.seconds);
            p.cpu = t.cpu.empty() ? t.cpu_average : std::optional(summarize(t.cpu).median);
            p.renderer = t.render.renderer;
            p.error = truth_error(*truth, *t.render.image, covered);
          }
          print_point(progress, p);
          points.push_back(std::move(p));
        }
      }
    }
  }
  return points;
}

}  // namespace glc
