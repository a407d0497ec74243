#include "harness/explore/explore.h"

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <filesystem>
#include <map>
#include <mutex>
#include <set>
#include <thread>

#include "harness/backends/catalog.h"
#include "harness/explore/deviation_models.h"
#include "harness/explore/generator.h"
#include "harness/explore/geometry_rules.h"
#include "harness/explore/known_deviations.h"
#include "harness/explore/rng.h"
#include "harness/explore/scene_file.h"

namespace glc {
namespace {

using Clock = std::chrono::steady_clock;

// What groups hits before minimizing: the pair, the kind and the scene's feature bits.
std::string group_key(const Disagreement& d, const Scene& scene) {
  const Features f = scene.features();
  std::string key = d.pair.label() + "|" + d.kind + "|";
  for (const bool b :
       {f.lighting, f.local_viewer, f.two_side, f.separate_specular, f.color_material, f.normalize,
        f.rescale_normal, f.flat, f.cull_face, f.depth_test, f.spot_lights != 0,
        f.positional_lights != 0, f.attenuated_lights != 0})
    key += b ? '1' : '0';
  return key;
}

class Exploration {
 public:
  Exploration(const ExploreOptions& options, Oracle& oracle, std::FILE* progress)
      : options_(options),
        oracle_(oracle),
        progress_(progress),
        start_(Clock::now()),
        known_(options.known_cases, options.out_dir + "/work/known") {
    backends_ = options.backends.empty() ? default_explore_backends() : options.backends;
  }

  ExploreResult run() {
    std::vector<std::thread> threads;
    const int jobs = std::max(1, options_.jobs);
    for (int t = 0; t < jobs; ++t) threads.emplace_back([this, t] { work(t); });
    {
      std::unique_lock<std::mutex> lock(mutex_);
      const bool tty = progress_ && isatty(fileno(progress_));
      auto last_line = Clock::now();
      while (running_ > 0) {
        done_.wait_for(lock, std::chrono::seconds(1));
        if (!progress_) continue;
        if (tty) {
          std::fprintf(progress_, "\r%s", line().c_str());
          std::fflush(progress_);
        } else if (Clock::now() - last_line > std::chrono::seconds(15)) {
          std::fprintf(progress_, "%s\n", line().c_str());
          last_line = Clock::now();
        }
      }
      if (progress_) std::fprintf(progress_, tty ? "\r%s\n" : "%s\n", line().c_str());
    }
    for (std::thread& t : threads) t.join();
    result_.stats.seconds = elapsed();
    result_.stats.coverage_total = coverage_items().size();
    result_.stats.coverage_reached = coverage_.size();
    for (const std::string& item : coverage_items())
      if (!coverage_.count(item)) result_.stats.coverage_missing.push_back(item);
    return std::move(result_);
  }

 private:
  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
  double remaining() const { return options_.budget_seconds - elapsed(); }

  // Called with mutex_ held.
  std::string line() const {
    const ExploreStats& s = result_.stats;
    const double t = std::max(elapsed(), 1e-3);
    long known = 0;
    for (const Finding& f : result_.findings) known += f.known.empty() ? 0 : 1;
    char buf[320];
    std::snprintf(buf, sizeof buf,
                  "explore %.0fs: %ld scenes (%.2f/s), %ld comparisons (%.1f/s), %ld hits, %zu "
                  "findings (%ld known), coverage %zu/%zu",
                  t, s.scenes, s.scenes / t, s.comparisons, s.comparisons / t, s.hits,
                  result_.findings.size() - known, known, coverage_.size(),
                  coverage_items().size());
    return buf;
  }

  void work(int thread) {
    const std::string scratch = options_.out_dir + "/work/t" + std::to_string(thread);
    for (;;) {
      std::uint64_t index = 0;
      {
        std::lock_guard<std::mutex> lock(mutex_);
        if (remaining() <= 0 ||
            (options_.max_scenes > 0 &&
             next_ >= options_.first_scene + static_cast<std::uint64_t>(options_.max_scenes)))
          break;
        index = next_++;
      }
      scene(index, scratch);
    }
    std::lock_guard<std::mutex> lock(mutex_);
    --running_;
    done_.notify_all();
  }

  void scene(std::uint64_t index, const std::string& scratch) {
    const std::uint64_t seed = scene_seed(options_.seed, index);
    GeneratedScene generated = generate_scene(seed);
    LoadedCase loaded;
    try {
      loaded = write_and_load(generated.doc, scratch + "/scene.yaml");
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++result_.stats.scenes;
      if (result_.stats.invalid_scenes++ == 0)
        result_.stats.first_invalid = "scene " + std::to_string(index) + ": " + e.what();
      return;
    }
    if (!open_polygon_reason(loaded.scene).empty()) {
      std::lock_guard<std::mutex> lock(mutex_);
      ++result_.stats.scenes;
      ++result_.stats.open_scenes;
      return;
    }
    const std::vector<CheckPair> pairs = plan_check_pairs(loaded, backends_);
    const std::vector<std::optional<Disagreement>> verdicts = oracle_.judge(loaded, pairs);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++result_.stats.scenes;
      result_.stats.comparisons += static_cast<long>(pairs.size());
      coverage_.insert(generated.coverage.begin(), generated.coverage.end());
    }
    // One bug of a scene usually shows on several pairs (osmesa, egl, softpipe, their submit
    // paths): a case minimized for one pair is tried on the scene's other hits first, and
    // shrunk again only for a hit it does not reproduce.
    std::vector<std::pair<std::string, CaseNode>> shrunk;  // this scene's: kind, minimized case
    std::set<std::string> disagreeing;  // the actual backends of this scene's hits
    for (const std::optional<Disagreement>& d : verdicts)
      if (d) disagreeing.insert(d->pair.actual.backend);
    for (const std::optional<Disagreement>& d : verdicts) {
      if (!d) continue;
      if (builtin_explained(loaded, *d, disagreeing, generated.doc, index, seed)) continue;
      if (reuse(shrunk, generated.doc, loaded, *d, index, seed, scratch)) continue;
      if (std::optional<CaseNode> m = hit(generated.doc, loaded, *d, index, seed, scratch))
        shrunk.emplace_back(d->kind, std::move(*m));
    }
  }

  // Whether one of `shrunk` shows d's disagreement on d's pair (same kind, unexplained); if so
  // the hit is recorded under that case's keys.
  bool reuse(const std::vector<std::pair<std::string, CaseNode>>& shrunk, const CaseNode& doc,
             const LoadedCase& loaded, const Disagreement& d, std::uint64_t index,
             std::uint64_t seed, const std::string& scratch) {
    for (const auto& [kind, small] : shrunk) {
      if (kind != d.kind) continue;
      try {
        const LoadedCase c = write_and_load(small, scratch + "/reuse.yaml");
        const auto v = oracle_.judge(c, {d.pair});
        {
          std::lock_guard<std::mutex> lock(mutex_);
          ++result_.stats.minimize_comparisons;
        }
        if (!v.front() || v.front()->kind != d.kind ||
            !explaining_models(oracle_, c, *v.front()).empty())
          continue;
        Signature sig{d.pair.label(), d.kind, state_keys(small)};
        const std::string known = recognised(sig);
        {
          std::lock_guard<std::mutex> lock(mutex_);
          ++result_.stats.hits;
        }
        record(sig, known, small, doc, *v.front(), index, seed, 0, group_key(d, loaded.scene));
        return true;
      } catch (const std::exception&) {
      }
    }
    return false;
  }

  // Records one disagreeing verdict; returns the case it minimized to, if it minimized.
  std::optional<CaseNode> hit(const CaseNode& doc, const LoadedCase& loaded, const Disagreement& d,
                              std::uint64_t index, std::uint64_t seed, const std::string& scratch) {
    if (const auto models = explaining_models(oracle_, loaded, d); !models.empty()) {
      explained(doc, d, models, index, seed);
      return std::nullopt;
    }
    const std::string group = group_key(d, loaded.scene);
    {
      std::lock_guard<std::mutex> lock(mutex_);
      ++result_.stats.hits;
      auto it = groups_.find(group);
      if (it != groups_.end() && it->second.minimized >= options_.minimize_per_group) {
        // Counted towards the signature this group minimized to most recently.
        Finding& f = result_.findings[it->second.finding];
        ++f.hits;
        if (f.scene_indices.size() < 8) f.scene_indices.push_back(index);
        return std::nullopt;
      }
      ++groups_[group].minimized;
    }
    CaseNode start = doc;
    start.erase("description");
    const std::string path = scratch + "/minimize.yaml";
    long tests = 0;
    const auto still_fails = [&](const CaseNode& candidate) {
      try {
        const LoadedCase c = write_and_load(candidate, path);
        if (!c.warnings.empty()) return false;  // probably not what a person would mean
        if (!open_polygon_reason(c.scene).empty()) return false;  // the spec leaves it open
        ++tests;
        const auto v = oracle_.judge(c, {d.pair});
        // Shrinking must keep what no modelled deviation explains, not slide into one.
        return v.front().has_value() && v.front()->kind == d.kind &&
               explaining_models(oracle_, c, *v.front()).empty();
      } catch (const std::exception&) {
        return false;
      }
    };
    MinimizeLimits limits = options_.minimize;
    limits.max_seconds = std::max(1.0, std::min(limits.max_seconds, remaining()));
    const MinimizeResult m = minimize_case(start, still_fails, limits);
    // The minimized case judged once more, for the images and the pixel of the report.
    Disagreement final_d = d;
    try {
      const LoadedCase c = write_and_load(m.doc, path);
      const auto v = oracle_.judge(c, {d.pair});
      if (v.front()) final_d = *v.front();
    } catch (const std::exception&) {
    }
    Signature sig{d.pair.label(), d.kind, state_keys(m.doc)};
    const std::string known = recognised(sig);
    record(sig, known, m.doc, doc, std::move(final_d), index, seed, tests, group);
    return m.doc;
  }

  // A hit under its signature: a new finding, or one more scene of an existing one.
  void record(const Signature& sig, const std::string& known, const CaseNode& minimized,
              const CaseNode& doc, Disagreement final_d, std::uint64_t index, std::uint64_t seed,
              long tests, const std::string& group) {
    std::lock_guard<std::mutex> lock(mutex_);
    result_.stats.minimize_comparisons += tests;
    const std::size_t at = finding_for(sig, known, minimized, doc, std::move(final_d), index, seed);
    Finding& f = result_.findings[at];
    if (f.hits == 1) f.minimize_tests = static_cast<int>(tests);
    ++f.minimized_hits;
    groups_[group].finding = at;
  }

  // The finding of `sig`, made from the rest when it is new, with this scene counted; called
  // with mutex_ held.
  std::size_t finding_for(const Signature& sig, const std::string& known, const CaseNode& small,
                          const CaseNode& doc, Disagreement d, std::uint64_t index,
                          std::uint64_t seed) {
    std::size_t at = 0;
    while (at < result_.findings.size() && result_.findings[at].signature != sig) ++at;
    if (at == result_.findings.size()) {
      Finding f;
      f.signature = sig;
      f.known = known;
      f.minimized = small;
      f.minimized.erase("description");
      f.original = doc;
      f.disagreement = std::move(d);
      f.scene_index = index;
      f.scene_seed = seed;
      result_.findings.push_back(std::move(f));
    }
    Finding& f = result_.findings[at];
    ++f.hits;
    if (f.scene_indices.size() < 8) f.scene_indices.push_back(index);
    return at;
  }

  // An image hit of a backend that reads the derived built-ins, where the row lighting the same
  // way from the primary ones agrees in this scene and the built-in state probe shows recorded
  // deviations and nothing else: the difference is those deviations' (catalog.h
  // same_program_as).
  bool builtin_explained(const LoadedCase& loaded, const Disagreement& d,
                         const std::set<std::string>& disagreeing, const CaseNode& doc,
                         std::uint64_t index, std::uint64_t seed) {
    const CatalogRow* row = find_backend(d.pair.actual.backend);
    if (d.kind != "image" || !row || row->same_program_as.empty()) return false;
    const std::string twin(row->same_program_as);
    if (disagreeing.count(twin) || !std::count(backends_.begin(), backends_.end(), twin))
      return false;
    const std::vector<std::string> ids = oracle_.shown_builtin_deviations(loaded);
    if (ids.empty()) return false;
    std::string names;
    for (const std::string& id : ids) names += (names.empty() ? "" : " + ") + id;
    record_explained({d.pair.label(), d.kind, {"builtin=" + names}},
                     "recorded built-in deviation " + names +
                         " (harness/builtins/builtin_deviations.cpp; " + twin +
                         " agrees in this scene)",
                     doc, d, index, seed);
    return true;
  }

  // The recorded deviation a signature is, by its keys; records of modelled deviations are left
  // to their models (records_a_model).
  std::string recognised(const Signature& sig) {
    const std::string known = known_.recognise(sig, oracle_, options_.minimize);
    return records_a_model(known.substr(0, known.find(" ("))) ? std::string() : known;
  }

  // A hit that modelled deviations explain: one finding per pair and set of models, not
  // minimized (the model's recorded case is its small form), counted apart as known.
  void explained(const CaseNode& doc, const Disagreement& d,
                 const std::vector<const DeviationModel*>& models, std::uint64_t index,
                 std::uint64_t seed) {
    const std::string names = model_names(models);
    std::string records;
    for (const DeviationModel* m : models)
      for (const std::string_view r : m->records)
        records += (records.empty() ? "" : ", ") + std::string(r);
    record_explained({d.pair.label(), d.kind, {"modelled=" + names}},
                     "modelled deviation " + names + " (recorded in " + records + ")", doc, d,
                     index, seed);
  }

  // An explained hit: one finding per signature, not minimized (the scene as generated stands
  // for it), counted apart as known.
  void record_explained(const Signature& sig, const std::string& known, const CaseNode& doc,
                        const Disagreement& d, std::uint64_t index, std::uint64_t seed) {
    std::lock_guard<std::mutex> lock(mutex_);
    ++result_.stats.hits;
    ++result_.stats.explained_hits;
    finding_for(sig, known, doc, doc, d, index, seed);
  }

  struct Group {
    int minimized = 0;
    std::size_t finding = 0;
  };

  const ExploreOptions& options_;
  Oracle& oracle_;
  std::FILE* progress_;
  Clock::time_point start_;
  KnownDeviations known_;
  std::vector<std::string> backends_;
  std::mutex mutex_;
  std::condition_variable done_;
  int running_ = std::max(1, options_.jobs);
  std::uint64_t next_ = options_.first_scene;
  std::set<std::string> coverage_;
  std::map<std::string, Group> groups_;
  ExploreResult result_;
};

}  // namespace

ExploreResult explore(const ExploreOptions& options, Oracle& oracle, std::FILE* progress) {
  std::filesystem::create_directories(options.out_dir + "/work/known");
  return Exploration(options, oracle, progress).run();
}

CaseNode explore_scene(std::uint64_t seed, std::uint64_t index) {
  return generate_scene(scene_seed(seed, index)).doc;
}

}  // namespace glc
