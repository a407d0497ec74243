#include "harness/cli/bench_options.h"

#include <algorithm>
#include <stdexcept>

#include "harness/backends/backend.h"
#include "harness/backends/catalog.h"
#include "harness/bench/sweep_scenes.h"
#include "harness/cli/option_tokens.h"
#include "harness/isolation/worker_request.h"

namespace glc {
namespace {

// The built-in names and their submit-path variants (osmesa@vbo, ...): a user's glsl:VERT,FRAG
// pair has no double reference of its own shading to measure accuracy against, so it is graded,
// not benchmarked.
void check_backend(const std::string& name) {
  const auto& names = known_backend_names();
  const auto& variants = submit_variant_names();
  if (std::find(names.begin(), names.end(), name) == names.end() &&
      std::find(variants.begin(), variants.end(), name) == variants.end())
    throw std::invalid_argument("unknown backend '" + name + "' (known: " + known_backend_list() +
                                ")");
}

std::vector<int> positive_ints(const std::string& option, const std::string& text) {
  std::vector<int> out;
  for (const std::string& v : split_commas(text)) out.push_back(parse_positive_int(option, v));
  if (out.empty()) throw std::invalid_argument(option + " needs at least one number");
  return out;
}

std::vector<std::string> names_from(const std::string& option, const std::string& text,
                                    const std::vector<std::string>& known) {
  std::vector<std::string> out = split_commas(text);
  if (out.empty()) throw std::invalid_argument(option + " needs at least one name");
  for (const std::string& v : out) {
    if (std::find(known.begin(), known.end(), v) != known.end()) continue;
    std::string list;
    for (const std::string& k : known) list += (list.empty() ? "" : ", ") + k;
    throw std::invalid_argument(option + ": unknown '" + v + "' (known: " + list + ")");
  }
  return out;
}

// The sweep's sizes are square framebuffers, each side as --size allows.
std::vector<int> sweep_sizes(const std::string& option, const std::string& text) {
  std::vector<int> out = positive_ints(option, text);
  for (int n : out)
    if (n > 8192) throw std::invalid_argument(option + ": " + std::to_string(n) + " is over 8192");
  return out;
}

// Tessellations as meshes accept them (harness/case/work_limits.h bounds a mesh's divisions).
std::vector<int> sweep_slices(const std::string& option, const std::string& text) {
  std::vector<int> out = positive_ints(option, text);
  for (int n : out)
    if (n < 4 || n > 1024)
      throw std::invalid_argument(option + ": " + std::to_string(n) + " is outside 4..1024");
  return out;
}

}  // namespace

BenchOptions parse_bench_options(const Args& args) {
  BenchOptions o;
  bool size_given = false;
  for (const auto& [positional, a, v] : tokenize_options(args, {"--sweep", "--features"})) {
    if (positional) {
      o.cases.push_back(v);
      continue;
    }
    if (a == "--backends") {
      o.backends = split_commas(v);
      if (o.backends.empty()) throw std::invalid_argument("--backends needs at least one name");
      for (const std::string& b : o.backends) check_backend(b);
    } else if (a == "--repeat") {
      o.repeat = parse_positive_int(a, v);
    } else if (a == "--size") {
      o.size = parse_size(a, v);
      size_given = true;
    } else if (a == "--sweep") {
      o.sweep = true;
    } else if (a == "--features") {
      o.features = true;
    } else if (a == "--scenes") {
      std::vector<std::string> known;
      for (const SweepScene& s : sweep_scenes()) known.emplace_back(s.name);
      o.scenes = names_from(a, v, known);
    } else if (a == "--slices") {
      o.slices = sweep_slices(a, v);
    } else if (a == "--sizes") {
      o.sizes = sweep_sizes(a, v);
    } else if (a == "--shadings") {
      o.shadings = names_from(a, v, {"flat", "gouraud", "phong"});
    } else if (a == "--precisions") {
      o.precisions = names_from(a, v, {"double", "float"});
    } else if (a == "--out") {
      o.out_dir = v;
    } else if (a == "--cases-root") {
      o.cases_root = v;
    } else {
      throw std::invalid_argument("unknown option '" + a + "'");
    }
  }
  const bool sweep_only = !o.scenes.empty() || !o.slices.empty() || !o.sizes.empty() ||
                          !o.shadings.empty() || !o.precisions.empty();
  if (sweep_only && !o.sweep)
    throw std::invalid_argument(
        "--scenes, --slices, --sizes, --shadings and --precisions need --sweep");
  if (o.features && (o.sweep || !o.cases.empty()))
    throw std::invalid_argument("--features renders its own sphere; it takes no CASES nor --sweep");
  if (o.sweep && !o.cases.empty())
    throw std::invalid_argument("--sweep renders its own scenes; it takes no CASES");
  if (o.sweep && size_given)
    throw std::invalid_argument("--sweep takes square sizes as --sizes N,M, not --size");
  if (o.backends.empty() && !o.sweep && !o.features) o.backends = known_backend_names();
  return o;
}

}  // namespace glc
