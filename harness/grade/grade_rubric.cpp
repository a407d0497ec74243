#include "harness/grade/grade_rubric.h"

#include <algorithm>
#include <filesystem>
#include <map>
#include <optional>
#include <stdexcept>

#include "harness/backends/backend.h"
#include "harness/backends/catalog.h"
#include "harness/case/case_files.h"
#include "harness/case/key_spec.h"
#include "harness/case/reading.h"
#include "harness/case/validate.h"
#include "harness/case/yaml_reader.h"
#include "harness/grade/grade_credit.h"
#include "harness/isolation/isolated_render.h"

namespace glc {
namespace {

namespace fs = std::filesystem;

Field field(std::string name, Kind kind, std::string doc, bool required = false) {
  Spec s;
  s.kind = kind;
  s.doc = std::move(doc);
  return {std::move(name), std::move(s), required};
}

Field ranged(std::string name, Kind kind, std::string doc, Range range, bool required = false) {
  Field f = field(std::move(name), kind, std::move(doc), required);
  f.spec.range = std::move(range);
  return f;
}

Range between(double min, double max) {
  Range r;
  r.min = min;
  r.max = max;
  return r;
}

Field backend_field() {
  Field f = field("expected", Kind::enumeration, "the backend the student's image must match");
  f.spec.values = known_backend_names();
  return f;
}

// Checked as text here and against the four names by visibility_of, whose message lists them.
Field visibility_field() {
  return field("visibility", Kind::string, "who sees the item (Gradescope's settings)");
}

Visibility visibility_of(const std::string& file, const YAML::Node& node, Visibility fallback) {
  if (!node) return fallback;
  if (const auto v = parse_visibility(node.Scalar())) return *v;
  std::string allowed;
  for (const std::string& name : visibility_names())
    allowed += (allowed.empty() ? "" : ", ") + name;
  fail_at(file, node, "unknown visibility '" + node.Scalar() + "', expected one of " + allowed);
}

Spec object(std::vector<Field> fields);

// Partial credit (grade_credit.h): the rule, its tiers, and the accepted readings.
Field credit_field() {
  Field f = field("credit", Kind::enumeration, "how the item's points are earned");
  f.spec.values = credit_rule_names();
  return f;
}

Field tiers_field() {
  Spec tier =
      object({ranged("max_lsb", Kind::integer, "the largest difference", between(0, 255), true),
              ranged("share", Kind::number, "of the points", between(0, 1), true)});
  Field f = field("tiers", Kind::list, "credit: tiers, e.g. [{max_lsb: 4, share: 0.5}]");
  f.spec.element = {tier};
  f.spec.min_length = 1;
  return f;
}

Field accept_field() {
  Spec name;
  name.kind = Kind::enumeration;
  for (const AcceptedVariant& v : accepted_variants()) name.values.emplace_back(v.name);
  Field f = field("accept", Kind::list, "other correct readings the image may match");
  f.spec.element = {name};
  return f;
}

Spec object(std::vector<Field> fields) {
  Spec s;
  s.kind = Kind::object;
  s.fields = std::move(fields);
  return s;
}

// The rubric's vocabulary, checked by the case loader's validator (validate.h).
const Spec& rubric_spec() {
  static const Spec spec = [] {
    Spec item = object({field("case", Kind::string, "a case file"),
                        field("folder", Kind::string, "every case under a folder"), backend_field(),
                        ranged("threshold", Kind::integer, "LSB per channel", between(0, 255)),
                        ranged("edge", Kind::integer, "edge excuse radius", between(0, 64)),
                        ranged("points", Kind::number, "points for a pass", between(0, 1e6), true),
                        field("name", Kind::string, "what students see the item called"),
                        visibility_field(), credit_field(), tiers_field(), accept_field()});
    item.exactly_one_of = {"case", "folder"};
    Spec items;
    items.kind = Kind::list;
    items.element = {item};
    items.min_length = 1;
    Range timeout = between(0, kMaxTimeoutSeconds);
    timeout.exclusive_min = true;
    // The top level's required keys are checked by require_keys, in a rubric's words.
    return object({field("title", Kind::string, "the assignment"),
                   {"shaders",
                    object({field("vertex", Kind::string, "vertex shader file", true),
                            field("fragment", Kind::string, "fragment shader file", true)}),
                    false},
                   ranged("timeout", Kind::number, "seconds per render", timeout),
                   backend_field(),
                   visibility_field(),
                   field("show_hidden_names", Kind::boolean, "hidden items' names show"),
                   field("cases_root", Kind::string, "a folder of cases, from the rubric's"),
                   {"items", items, false}});
  }();
  return spec;
}

void require_keys(const YAML::Node& root, const std::string& file) {
  for (const char* key : {"title", "shaders", "items"})
    if (!root[key])
      fail_at(file, root, std::string("the rubric is missing required key '") + key + "'");
}

// A shader name is a path inside the submission folder.
std::string shader_name(const std::string& file, const YAML::Node& node) {
  const fs::path p(node.Scalar());
  for (const fs::path& part : p)
    if (part == "..") fail_at(file, node, "a shader file must stay inside the submission folder");
  if (p.is_absolute() || p.empty())
    fail_at(file, node,
            "a shader file is a path inside the submission folder, got '" + node.Scalar() + "'");
  return p.lexically_normal().string();
}

struct Found {
  fs::path root;  // beside the rubric or the cases root: case names are relative to it
  fs::path path;
};

class ItemReader {
 public:
  ItemReader(const std::string& file, const std::string& own_cases_root,
             const std::string& cases_root)
      : file_(file) {
    fs::path beside = fs::path(file).parent_path();
    if (beside.empty()) beside = ".";
    roots_ = {beside};
    if (!own_cases_root.empty()) roots_.push_back((beside / own_cases_root).lexically_normal());
    roots_.push_back(fs::path(cases_root));
  }

  void read(const YAML::Node& item, const std::string& default_expected,
            Visibility default_visibility, Rubric& rubric) {
    const YAML::Node expected_node = item["expected"];
    if (!expected_node && default_expected.empty())
      fail_at(file_, item, "item has no 'expected' backend and the rubric gives no default");
    RubricItem base;
    base.expected = expected_node ? expected_node.Scalar() : default_expected;
    base.tolerance.threshold = value_or(item, "threshold", 1, number_of);
    base.tolerance.edge = value_or(item, "edge", 1, number_of);
    base.visibility = visibility_of(file_, item["visibility"], default_visibility);
    base.credit = credit_of(item);
    if (const YAML::Node accept = item["accept"])
      for (const YAML::Node& v : accept) base.accept.push_back(v.Scalar());
    const double points = number_of(item["points"]);
    const YAML::Node at = item["case"] ? item["case"] : item["folder"];
    const std::vector<Found> cases = item["case"] ? std::vector<Found>{find_case(at)} : folder(at);
    const std::string name = item["name"] ? item["name"].Scalar() : "";
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const Found& c = cases[i];
      RubricItem r = base;
      r.loaded = load_case(c.path.string(), c.root.string(), backend_vocabulary());
      r.points = points / static_cast<double>(cases.size());
      r.name = name.empty() ? r.loaded.name
               : cases.size() == 1
                   ? name
                   : name + " " + std::to_string(i + 1) + "/" + std::to_string(cases.size());
      check(r, at, expected_node ? expected_node : at);
      rubric.items.push_back(std::move(r));
    }
  }

 private:
  Credit credit_of(const YAML::Node& item) const {
    Credit c;
    if (const YAML::Node rule = item["credit"]) c.rule = *parse_credit_rule(rule.Scalar());
    const YAML::Node tiers = item["tiers"];
    if (c.rule == CreditRule::tiers && !tiers)
      fail_at(file_, item["credit"],
              "credit: tiers needs a 'tiers' list, e.g. [{max_lsb: 4, share: 0.5}]");
    if (tiers && c.rule != CreditRule::tiers)
      fail_at(file_, tiers, "'tiers' applies only with credit: tiers");
    if (tiers)
      for (const YAML::Node& t : tiers)
        c.tiers.push_back({static_cast<int>(number_of(t["max_lsb"])), number_of(t["share"])});
    std::sort(c.tiers.begin(), c.tiers.end(),
              [](const CreditTier& a, const CreditTier& b) { return a.max_lsb < b.max_lsb; });
    return c;
  }

  std::string where() const {
    std::string text = "beside the rubric (" + roots_[0].string() + "/)";
    for (std::size_t i = 1; i < roots_.size(); ++i)
      text += (i + 1 == roots_.size() ? " or under " : ", under ") + roots_[i].string() + "/";
    return text;
  }

  std::optional<Found> find(const std::string& relative, bool directory) const {
    const fs::path rel(relative);
    if (rel.is_absolute()) return Found{rel.parent_path(), rel};
    for (const fs::path& root : roots_) {
      const fs::path p = (root / rel).lexically_normal();
      if (directory ? fs::is_directory(p) : fs::is_regular_file(p)) return Found{root, p};
    }
    return std::nullopt;
  }

  Found find_case(const YAML::Node& node) const {
    const std::string name = node.Scalar();
    if (auto f = find(name, false)) return *f;
    if (!name.ends_with(".yaml"))
      if (auto f = find(name + ".yaml", false)) return *f;
    fail_at(file_, node, "case '" + name + "' not found " + where());
  }

  std::vector<Found> folder(const YAML::Node& node) const {
    const std::optional<Found> dir = find(node.Scalar(), true);
    if (!dir) fail_at(file_, node, "folder '" + node.Scalar() + "' not found " + where());
    std::vector<std::string> files;
    try {
      files = discover_case_files({dir->path.string()});
    } catch (const std::invalid_argument& e) {
      fail_at(file_, node, "folder '" + node.Scalar() + "': " + e.what());
    }
    std::vector<Found> cases;
    for (const std::string& f : files) cases.push_back({dir->root, f});
    if (cases.empty()) fail_at(file_, node, "folder '" + node.Scalar() + "' holds no case");
    return cases;
  }

  void check(const RubricItem& r, const YAML::Node& case_node, const YAML::Node& expected_node) {
    if (cannot_render(r.expected, r.loaded.expect.reference_only))
      fail_at(file_, expected_node,
              "case '" + r.loaded.name + "' uses specular_model: reflection, which " + r.expected +
                  " cannot render; expect a reference backend");
    const auto [seen, fresh] = seen_.emplace(r.loaded.name, location_of(case_node).line);
    if (!fresh)
      fail_at(file_, case_node,
              "case '" + r.loaded.name + "' is already graded by the item on line " +
                  std::to_string(seen->second));
  }

  const std::string& file_;
  std::vector<fs::path> roots_;      // beside the rubric, its cases_root, the command's cases root
  std::map<std::string, int> seen_;  // case name -> rubric line of its item
};

}  // namespace

double Rubric::max_points() const {
  double total = 0;
  for (const RubricItem& i : items) total += i.points;
  return total;
}

Rubric load_rubric(const std::string& path, const std::string& cases_root) {
  if (!fs::is_regular_file(path)) throw CaseError(path, 1, 1, "cannot read the rubric file");
  const YAML::Node root = read_case_yaml(path);
  if (!root.IsMap()) {
    const Location l = location_of(root);
    throw CaseError(path, l.line, l.column,
                    "a rubric must be a mapping of keys (title, shaders, items, ...)");
  }
  validate_node(root, rubric_spec(), path, backend_vocabulary());
  require_keys(root, path);
  Rubric rubric;
  rubric.path = path;
  rubric.title = root["title"].Scalar();
  rubric.vertex_shader = shader_name(path, root["shaders"]["vertex"]);
  rubric.fragment_shader = shader_name(path, root["shaders"]["fragment"]);
  if (rubric.vertex_shader == rubric.fragment_shader)
    fail_at(path, root["shaders"], "the vertex and fragment shaders must be different files");
  rubric.timeout_seconds = value_or(root, "timeout", rubric.timeout_seconds, number_of);
  const std::string default_expected = root["expected"] ? root["expected"].Scalar() : "";
  const Visibility default_visibility =
      visibility_of(path, root["visibility"], Visibility::visible);
  rubric.show_hidden_names = value_or(root, "show_hidden_names", false, boolean_of);
  const std::string own_root = root["cases_root"] ? root["cases_root"].Scalar() : "";
  if (!own_root.empty()) {
    const fs::path beside = fs::path(path).parent_path();
    if (!fs::is_directory((beside.empty() ? fs::path(".") : beside) / own_root))
      fail_at(path, root["cases_root"],
              "cases_root '" + own_root +
                  "' is not a folder, expected a folder of cases relative "
                  "to the rubric's folder");
  }
  ItemReader reader(path, own_root, cases_root);
  for (const YAML::Node& item : root["items"])
    reader.read(item, default_expected, default_visibility, rubric);
  if (rubric.max_points() <= 0) fail_at(path, root["items"], "the items' points add up to 0");
  return rubric;
}

}  // namespace glc
