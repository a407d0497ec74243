#include "harness/explore/minimizer.h"

#include <chrono>
#include <cmath>
#include <set>
#include <string>
#include <vector>

namespace glc {
namespace {

// A path from the root: mapping keys and sequence indices.
struct Step {
  bool is_index = false;
  std::string key{};
  std::size_t index = 0;
};
using Path = std::vector<Step>;

CaseNode* resolve(CaseNode& root, const Path& path) {
  CaseNode* n = &root;
  for (const Step& s : path) {
    if (s.is_index) {
      if (!n->is_sequence() || s.index >= n->items.size()) return nullptr;
      n = &n->items[s.index];
    } else {
      n = n->find(s.key);
      if (!n) return nullptr;
    }
  }
  return n;
}

std::string last_key(const Path& path) {
  for (auto it = path.rbegin(); it != path.rend(); ++it)
    if (!it->is_index) return it->key;
  return {};
}

// Mappings that hold exactly one of their keys: removing that key leaves no valid case.
bool one_of_mapping(const std::string& key) {
  static const std::set<std::string> kOneOf = {"projection", "view", "mesh"};
  return kOneOf.count(key) > 0;
}

// Keys whose removal cannot give a valid case, or only an unrelated one.
bool protected_key(const Path& parent, const std::string& key) {
  if (parent.empty()) return key == "draws" || key == "size";  // size: shrink_size
  const std::string owner = last_key(parent);
  if (one_of_mapping(owner)) return true;
  if (owner == "transform") return true;  // a step's one key; the step itself is removable
  if (owner == "lights" && key == "index") return true;
  if (owner == "vertices" && key == "position") return true;
  if (owner == "rotate") return true;
  if (owner == "look_at" && key != "up") return true;
  if (owner == "draws" && (key == "mesh" || key == "vertices")) return true;
  return false;
}

// Every sequence whose items may be dropped, with the chunk granularity and minimum length.
struct ListSite {
  Path path{};
  std::size_t granularity = 1;
  std::size_t min_items = 0;
};

std::size_t vertex_granularity(const CaseNode& draw, std::size_t& min_items) {
  const CaseNode* p = draw.find("primitive");
  const std::string primitive = p ? p->text : "triangles";
  min_items = 3;
  if (primitive == "triangles") return 3;
  if (primitive == "quads") return min_items = 4;
  if (primitive == "quad_strip") {
    min_items = 4;
    return 2;
  }
  return 1;
}

void collect(const CaseNode& n, Path& path, std::vector<ListSite>& lists, std::vector<Path>& keys,
             std::vector<Path>& numbers) {
  if (n.is_mapping()) {
    for (const auto& [key, value] : n.entries) {
      path.push_back({false, key, 0});
      if (!protected_key(Path(path.begin(), path.end() - 1), key)) keys.push_back(path);
      if (value.is_sequence()) {
        ListSite site{path, 1, 0};
        if (key == "draws") site.min_items = 1;
        if (key == "vertices") site.granularity = vertex_granularity(n, site.min_items);
        if (key == "draws" || key == "lights" || key == "vertices" || key == "enable" ||
            key == "transform")
          lists.push_back(site);
      }
      collect(value, path, lists, keys, numbers);
      path.pop_back();
    }
  } else if (n.is_sequence()) {
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      path.push_back({true, {}, i});
      collect(n.items[i], path, lists, keys, numbers);
      path.pop_back();
    }
  } else if (!n.quoted &&
             (n.text.find('.') != std::string::npos || n.text.find('e') != std::string::npos) &&
             n.text.find_first_not_of("0123456789.e+-") == std::string::npos) {
    numbers.push_back(path);
  }
}

class Minimizer {
 public:
  Minimizer(CaseNode doc, const std::function<bool(const CaseNode&)>& still_fails,
            const MinimizeLimits& limits)
      : still_fails_(still_fails), limits_(limits), start_(std::chrono::steady_clock::now()) {
    result_.doc = std::move(doc);
  }

  MinimizeResult run() {
    shrink_size();
    for (int round = 0; round < 8 && !spent(); ++round) {
      const int before = result_.accepted;
      drop_list_items();
      drop_keys();
      dehomogenize();
      round_numbers();
      if (result_.accepted == before) break;
    }
    result_.budget_spent = spent();
    return std::move(result_);
  }

 private:
  bool spent() const {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    return result_.tests >= limits_.max_tests || seconds >= limits_.max_seconds;
  }

  // Tries a candidate; keeps it when the disagreement stays.
  bool attempt(CaseNode candidate) {
    if (spent() || candidate == result_.doc) return false;
    ++result_.tests;
    if (!still_fails_(candidate)) return false;
    result_.doc = std::move(candidate);
    ++result_.accepted;
    return true;
  }

  void shrink_size() {
    for (;;) {
      const CaseNode* size = result_.doc.find("size");
      if (!size || size->items.size() != 2) return;
      const int w = std::stoi(size->items[0].text), h = std::stoi(size->items[1].text);
      if (w <= limits_.min_size && h <= limits_.min_size) return;
      CaseNode c = result_.doc;
      c.set("size", CaseNode::numbers({double(std::max(limits_.min_size, w / 2)),
                                       double(std::max(limits_.min_size, h / 2))}));
      if (!attempt(std::move(c))) return;
    }
  }

  void drop_list_items() {
    // Sites are recollected after each kept edit: the paths shift.
    for (std::size_t s = 0;; ++s) {
      std::vector<ListSite> lists;
      std::vector<Path> keys, numbers;
      Path root;
      collect(result_.doc, root, lists, keys, numbers);
      if (s >= lists.size() || spent()) return;
      const ListSite site = lists[s];
      const std::size_t n = resolve(result_.doc, site.path)->items.size();
      std::size_t chunk =
          std::max<std::size_t>(site.granularity, n / 2 / site.granularity * site.granularity);
      while (chunk >= site.granularity && !spent()) {
        bool kept = false;
        const std::size_t len = resolve(result_.doc, site.path)->items.size();
        for (std::size_t at = 0; at + chunk <= len && len - chunk >= site.min_items;) {
          CaseNode c = result_.doc;
          std::vector<CaseNode>& items = resolve(c, site.path)->items;
          items.erase(items.begin() + static_cast<long>(at),
                      items.begin() + static_cast<long>(at + chunk));
          if (attempt(std::move(c))) {
            kept = true;
            break;
          }
          at += chunk;
        }
        if (!kept) {
          if (chunk == site.granularity) break;
          chunk = std::max(site.granularity, chunk / 2 / site.granularity * site.granularity);
        }
      }
    }
  }

  void drop_keys() {
    for (std::size_t k = 0;; ++k) {
      std::vector<ListSite> lists;
      std::vector<Path> keys, numbers;
      Path root;
      collect(result_.doc, root, lists, keys, numbers);
      if (k >= keys.size() || spent()) return;
      CaseNode c = result_.doc;
      const Path& path = keys[k];
      CaseNode* parent = resolve(c, Path(path.begin(), path.end() - 1));
      parent->erase(path.back().key);
      // Without `primitive` a vertex list is triangles: keep a whole number of them.
      if (path.back().key == "primitive")
        if (CaseNode* v = parent->find("vertices"); v && v->items.size() >= 3)
          v->items.resize(v->items.size() / 3 * 3);
      if (parent->is_mapping() && parent->entries.empty() && path.size() >= 2 &&
          !path[path.size() - 2].is_index) {
        // An emptied mapping goes too ({} and a missing key mean the same).
        CaseNode* grand = resolve(c, Path(path.begin(), path.end() - 2));
        grand->erase(path[path.size() - 2].key);
      }
      if (attempt(std::move(c))) --k;  // the next key now has this index
    }
  }

  // [x, y, z, w] vertices become [x/w, y/w, z/w], the same point with w = 1.
  void dehomogenize() {
    for (std::size_t i = 0;; ++i) {
      std::vector<ListSite> lists;
      std::vector<Path> keys, numbers;
      Path root;
      collect(result_.doc, root, lists, keys, numbers);
      std::vector<Path> positions;
      for (const ListSite& l : lists) {
        if (last_key(l.path) != "vertices") continue;
        const CaseNode* v = resolve(result_.doc, l.path);
        for (std::size_t k = 0; k < v->items.size(); ++k) {
          const CaseNode* p = v->items[k].find("position");
          if (!p || p->items.size() != 4) continue;
          Path path = l.path;
          path.push_back({true, {}, k});
          path.push_back({false, "position", 0});
          positions.push_back(path);
        }
      }
      if (i >= positions.size() || spent()) return;
      const CaseNode* p = resolve(result_.doc, positions[i]);
      const double w = std::stod(p->items[3].text);
      if (w == 0) continue;
      CaseNode c = result_.doc;
      *resolve(c, positions[i]) =
          CaseNode::numbers({std::stod(p->items[0].text) / w, std::stod(p->items[1].text) / w,
                             std::stod(p->items[2].text) / w});
      if (attempt(std::move(c))) --i;
    }
  }

  void round_numbers() {
    for (std::size_t i = 0;; ++i) {
      std::vector<ListSite> lists;
      std::vector<Path> keys, numbers;
      Path root;
      collect(result_.doc, root, lists, keys, numbers);
      if (i >= numbers.size() || spent()) return;
      const double value = std::stod(resolve(result_.doc, numbers[i])->text);
      for (const double scale : {1.0, 10.0, 100.0}) {
        const double rounded = std::round(value * scale) / scale;
        if (rounded == value) break;
        CaseNode c = result_.doc;
        *resolve(c, numbers[i]) = CaseNode::number(rounded);
        if (attempt(std::move(c))) break;
      }
      // A kept rounding to a whole number drops the path from the list: look at i again.
      std::vector<ListSite> l2;
      std::vector<Path> k2, n2;
      Path r2;
      collect(result_.doc, r2, l2, k2, n2);
      if (n2.size() < numbers.size()) --i;
    }
  }

  const std::function<bool(const CaseNode&)>& still_fails_;
  MinimizeLimits limits_;
  std::chrono::steady_clock::time_point start_;
  MinimizeResult result_;
};

}  // namespace

MinimizeResult minimize_case(CaseNode doc, const std::function<bool(const CaseNode&)>& still_fails,
                             const MinimizeLimits& limits) {
  return Minimizer(std::move(doc), still_fails, limits).run();
}

}  // namespace glc
