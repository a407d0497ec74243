// glconform grade's Gradescope output: every student's results.json in the autograder format
// (every required field, numbers as numbers), the single-submission mode of Gradescope's
// layout and tools/gradescope/run_autograder, and a hidden item that leaves no case name,
// image or number in the folder a student is given.
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

#include "tests/run_helpers.h"

namespace glc::test {
namespace {

const std::string kSource = GLC_SOURCE_DIR;
const fs::path kSubmissions = kSource + "/examples/grading/submissions";
const fs::path kCorrect = kSubmissions / "alice_correct";

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

// Just enough JSON to check the format: objects, arrays, strings, numbers, true/false/null.
struct Value {
  enum class Type { object, array, string, number, boolean, null } type = Type::null;
  std::map<std::string, Value> members{};
  std::vector<std::string> keys{};  // in file order
  std::vector<Value> items{};
  std::string text{};
  double number = 0;
  const Value& at(const std::string& key) const { return members.at(key); }
};

class Parser {
 public:
  explicit Parser(const std::string& text) : s_(text) {}
  Value parse() {
    Value v = value();
    space();
    REQUIRE(i_ == s_.size());
    return v;
  }

 private:
  void space() {
    while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
  }
  bool eat(char c) {
    space();
    if (i_ < s_.size() && s_[i_] == c) return ++i_, true;
    return false;
  }
  std::string string() {
    REQUIRE(eat('"'));
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (s_[i_] == '\\') {
        ++i_;
        const char e = s_[i_];
        out += e == 'n' ? '\n' : e == 't' ? '\t' : e == 'u' ? '?' : e;
        if (e == 'u') i_ += 4;
      } else {
        out += s_[i_];
      }
      ++i_;
    }
    REQUIRE(eat('"'));
    return out;
  }
  Value value() {
    space();
    Value v;
    REQUIRE(i_ < s_.size());
    if (eat('{')) {
      v.type = Value::Type::object;
      if (eat('}')) return v;
      do {
        const std::string key = string();
        REQUIRE(eat(':'));
        v.keys.push_back(key);
        v.members[key] = value();
      } while (eat(','));
      REQUIRE(eat('}'));
    } else if (eat('[')) {
      v.type = Value::Type::array;
      if (eat(']')) return v;
      do v.items.push_back(value());
      while (eat(','));
      REQUIRE(eat(']'));
    } else if (s_[i_] == '"') {
      v.type = Value::Type::string;
      v.text = string();
    } else if (s_.compare(i_, 4, "true") == 0 || s_.compare(i_, 5, "false") == 0) {
      v.type = Value::Type::boolean;
      i_ += s_[i_] == 't' ? 4 : 5;
    } else if (s_.compare(i_, 4, "null") == 0) {
      i_ += 4;
    } else {
      v.type = Value::Type::number;
      std::size_t used = 0;
      v.number = std::stod(s_.substr(i_), &used);
      i_ += used;
    }
    return v;
  }
  const std::string& s_;
  std::size_t i_ = 0;
};

Value parse_json_file(const fs::path& p) {
  const std::string text = read_text(p);
  INFO(p << ":\n" << text);
  return Parser(text).parse();
}

// The fields Gradescope's "Autograder Specifications" define, each of its JSON type.
void check_gradescope_format(const Value& root) {
  using T = Value::Type;
  REQUIRE(root.type == T::object);
  CHECK(root.at("score").type == T::number);
  CHECK(root.at("execution_time").type == T::number);
  CHECK(root.at("output").type == T::string);
  CHECK(root.at("stdout_visibility").text == "hidden");
  CHECK(root.at("visibility").type == T::string);
  REQUIRE(root.at("tests").type == T::array);
  double total = 0;
  for (const Value& t : root.at("tests").items) {
    REQUIRE(t.type == T::object);
    CHECK(t.at("name").type == T::string);
    CHECK(t.at("number").type == T::string);
    CHECK(t.at("score").type == T::number);
    CHECK(t.at("max_score").type == T::number);
    CHECK((t.at("status").text == "passed" || t.at("status").text == "failed"));
    CHECK(t.at("output").type == T::string);
    const std::string& v = t.at("visibility").text;
    CHECK((v == "visible" || v == "hidden" || v == "after_due_date" || v == "after_published"));
    total += t.at("score").number;
  }
  CHECK(root.at("score").number == Approx(total));
}

std::string all_files_text(const fs::path& dir) {
  std::string text;
  for (const fs::directory_entry& e : fs::recursive_directory_iterator(dir))
    text += e.path().string() + "\n" + (e.is_regular_file() ? read_text(e.path()) : "");
  return text;
}

TEST_CASE("grade: every student's results.json is in Gradescope's autograder format") {
  const fs::path dir = fresh_dir("grade_gradescope_class");
  fs::create_directories(dir / "class");
  for (const char* s : {"alice_correct", "bob_reflection", "carol_syntax"})
    fs::copy(kSubmissions / s, dir / "class" / s);
  const CommandResult r = run_glconform("grade " + q(dir / "class") + " --rubric " +
                                        q(kSource + "/examples/grading/phong_rubric.yaml") +
                                        " --out " + q(dir / "out") + " -j 3");
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const Value alice = parse_json_file(dir / "out/students/alice_correct/results.json");
  check_gradescope_format(alice);
  CHECK(alice.at("score").number == 10);
  REQUIRE(alice.at("tests").items.size() == 4);
  CHECK(alice.at("tests").items[2].at("name").text == "basics/specular_32");
  CHECK(alice.at("tests").items[2].at("max_score").number == 3);
  CHECK(alice.at("tests").items[2].at("status").text == "passed");
  CHECK(alice.at("tests").items[2].at("number").text == "3");

  const Value bob = parse_json_file(dir / "out/students/bob_reflection/results.json");
  check_gradescope_format(bob);
  CHECK(bob.at("score").number == 4);
  CHECK(bob.at("tests").items[2].at("status").text == "failed");
  CHECK_THAT(bob.at("tests").items[2].at("output").text,
             Catch::StartsWith("0 of 3 points; max difference"));

  // The compiler's log once, at the top, with the shader's name and no folder.
  const Value carol = parse_json_file(dir / "out/students/carol_syntax/results.json");
  check_gradescope_format(carol);
  CHECK(carol.at("score").number == 0);
  CHECK_THAT(carol.at("output").text,
             Catch::Contains("compile_error") && Catch::Contains("phong.frag: compile failed"));
  CHECK_THAT(carol.at("output").text, !Catch::Contains(kSource));
  for (const Value& t : carol.at("tests").items)
    CHECK_THAT(t.at("output").text, Catch::Contains("do not compile") && !Catch::Contains("0:"));

  // The suite's report of each student is the staff's view, under staff/.
  CHECK_THAT(read_text(dir / "out/staff/bob_reflection/results.json"),
             Catch::Contains("\"results\"") && Catch::Contains("\"worst_pixel\""));
}

TEST_CASE("grade: a hidden item shows nothing of its case, images or numbers to the student") {
  const fs::path dir = fresh_dir("grade_hidden");
  fs::create_directories(dir / "class");
  fs::copy(kSubmissions / "bob_reflection", dir / "class/bob");
  const CommandResult r = run_glconform("grade " + q(dir / "class") + " --rubric " +
                                        q(kSource + "/examples/grading/gradescope_rubric.yaml") +
                                        " --out " + q(dir / "out"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const fs::path student = dir / "out/students/bob";
  const std::string everything = all_files_text(student);
  CHECK_THAT(everything, !Catch::Contains("coarse_phong"));
  CHECK_THAT(everything, !Catch::Contains("shading/"));
  CHECK(!fs::exists(student / "images/item4"));
  CHECK(fs::exists(student / "images/item3/difference.png"));
  const Value results = parse_json_file(student / "results.json");
  check_gradescope_format(results);
  const Value& hidden = results.at("tests").items.at(3);
  CHECK(hidden.at("name").text == "Per-fragment lighting on a coarse mesh");
  CHECK(hidden.at("visibility").text == "hidden");
  CHECK(hidden.at("output").text == "hidden item: its result is not shown");
  CHECK(results.at("tests").items.at(2).at("visibility").text == "after_due_date");
  const std::string report = read_text(student / "report.html");
  CHECK_THAT(report, Catch::Contains("Per-fragment lighting on a coarse mesh"));
  CHECK_THAT(report, Catch::Contains("images/item3/yours.png"));
  // The staff's view keeps everything, the hidden item's case and images included.
  CHECK_THAT(read_text(dir / "out/staff/bob/report.html"), Catch::Contains("coarse_phong"));
  CHECK(fs::exists(dir / "out/staff/bob/images/shading/coarse_phong/actual.png"));
  CHECK_THAT(read_text(dir / "out/index.html"), Catch::Contains("shading/coarse_phong"));

  // Without show_hidden_names the item is "hidden item 4".
  std::string rubric = read_text(kSource + "/examples/grading/gradescope_rubric.yaml");
  rubric.replace(rubric.find("show_hidden_names: true"), 23, "show_hidden_names: false");
  rubric.replace(rubric.find("cases_root: ../../cases"), 23,
                 "cases_root: " + (fs::path(kSource) / "cases").string());
  write_text(dir / "unnamed.yaml", rubric);
  const CommandResult unnamed = run_glconform("grade " + q(dir / "class") + " --rubric " +
                                              q(dir / "unnamed.yaml") + " --out " + q(dir / "o2"));
  INFO(unnamed.output);
  REQUIRE(unnamed.exit_code == 0);
  const std::string hidden_names = all_files_text(dir / "o2/students/bob");
  CHECK_THAT(hidden_names, Catch::Contains("hidden item 4"));
  CHECK_THAT(hidden_names, !Catch::Contains("coarse mesh") && !Catch::Contains("coarse_phong"));
}

TEST_CASE("grade: an unknown visibility is refused at its FILE:LINE:COL naming the allowed ones") {
  const fs::path dir = fresh_dir("grade_bad_visibility");
  fs::create_directories(dir / "class/someone");
  write_text(dir / "rubric.yaml",
             "title: T\nshaders: {vertex: a.vert, fragment: a.frag}\nvisibility: secret\n"
             "items:\n  - {case: basics/ambient_diffuse, expected: reference, points: 1}\n");
  const std::string args = "grade " + q(dir / "class") + " --rubric " + q(dir / "rubric.yaml") +
                           " --out " + q(dir / "out") + " --cases-root " + q(kSource + "/cases");
  const CommandResult top = run_glconform(args);
  CHECK(top.exit_code == 2);
  CHECK_THAT(top.output, Catch::Contains((dir / "rubric.yaml").string() +
                                         ":3:13: unknown visibility 'secret', expected one of "
                                         "visible, hidden, after_due_date, after_published"));
  write_text(dir / "rubric.yaml",
             "title: T\nshaders: {vertex: a.vert, fragment: a.frag}\nitems:\n"
             "  - {case: basics/ambient_diffuse, expected: reference, points: 1, visibility: "
             "Hidden}\n");
  const CommandResult item = run_glconform(args);
  CHECK(item.exit_code == 2);
  CHECK_THAT(item.output, Catch::Contains((dir / "rubric.yaml").string() +
                                          ":4:80: unknown visibility 'Hidden'"));
  CHECK(!fs::exists(dir / "out"));
}

TEST_CASE("grade --submission grades Gradescope's layout into one results.json") {
  const fs::path dir = fresh_dir("grade_single");
  fs::create_directories(dir / "submission");
  fs::copy(kCorrect, dir / "submission");  // the shaders directly in the folder
  const std::string rubric = q(kSource + "/examples/grading/phong_rubric.yaml");
  const CommandResult r =
      run_glconform("grade --submission " + q(dir / "submission") + " --rubric " + rubric +
                    " --results " + q(dir / "results/results.json"));
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  const Value results = parse_json_file(dir / "results/results.json");
  check_gradescope_format(results);
  CHECK(results.at("score").number == 10);
  CHECK(std::distance(fs::directory_iterator(dir / "results"), fs::directory_iterator()) == 1);

  // A student who uploaded a folder: its one sub-folder holds the shaders.
  fs::create_directories(dir / "zipped/hw3");
  fs::copy(kSubmissions / "bob_reflection", dir / "zipped/hw3");
  const CommandResult nested =
      run_glconform("grade --submission " + q(dir / "zipped") + " --rubric " + rubric +
                    " --results " + q(dir / "nested.json"));
  INFO(nested.output);
  REQUIRE(nested.exit_code == 0);
  CHECK(parse_json_file(dir / "nested.json").at("score").number == 4);

  // The modes do not mix.
  const CommandResult mixed =
      run_glconform("grade " + q(dir) + " --submission " + q(dir / "submission") + " --rubric " +
                    rubric + " --results " + q(dir / "x.json"));
  CHECK(mixed.exit_code == 2);
  CHECK_THAT(mixed.output, Catch::Contains("SUBMISSIONS and --out are for a class"));
  CHECK(!fs::exists(dir / "x.json"));
}

TEST_CASE("tools/gradescope/run_autograder grades /autograder/submission into results.json") {
  const fs::path dir = fresh_dir("grade_run_autograder");
  fs::create_directories(dir / "source");
  fs::create_directories(dir / "submission");
  fs::copy(kSubmissions / "bob_reflection", dir / "submission");
  write_text(dir / "source/rubric.yaml",
             "title: Course\nshaders: {vertex: phong.vert, fragment: phong.frag}\n"
             "expected: reference-phong\nitems:\n  - {case: basics/ambient_diffuse, points: 2}\n"
             "  - {case: basics/specular_32, points: 3, visibility: after_published}\n");
  const std::string env = "GLC_SOURCE=" + q(dir / "source") + " GLC_ROOT=" + q(kSource) +
                          " GLCONFORM=" + q(GLC_PROGRAM) +
                          " GLC_SUBMISSION=" + q(dir / "submission") +
                          " GLC_RESULTS=" + q(dir / "results/results.json");
  const std::string command =
      "cd / && " + env + " '" + kSource + "/tools/gradescope/run_autograder' 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  REQUIRE(pipe);
  std::string output;
  std::array<char, 4096> buffer{};
  while (std::fgets(buffer.data(), buffer.size(), pipe)) output += buffer.data();
  const int status = ::pclose(pipe);
  INFO(output);
  REQUIRE(WIFEXITED(status));
  REQUIRE(WEXITSTATUS(status) == 0);
  const Value results = parse_json_file(dir / "results/results.json");
  check_gradescope_format(results);
  CHECK(results.at("score").number == 2);
  CHECK(results.at("tests").items.at(1).at("visibility").text == "after_published");
}

}  // namespace
}  // namespace glc::test
