// glconform grade --shard I/N and glconform merge over class folders: a class graded as shards,
// each into its own folder as a CI matrix's jobs would, joins into the folder one run over the
// whole class writes (harness/grade/grade_shards.h); a set that is not the shards of one class
// is refused before anything is written.
#include <set>
#include <string>

#include <catch2/catch.hpp>

#include "tests/csv_oracle.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

const std::string kSource = GLC_SOURCE_DIR;
const fs::path kSubmissions = kSource + "/examples/grading/submissions";
const std::string kRubric = kSource + "/examples/grading/phong_rubric.yaml";

std::string q(const fs::path& p) {
  return "'" + p.string() + "'";
}

// Every file under `dir`, relative to it, with its bytes.
std::map<std::string, std::string> tree(const fs::path& dir) {
  std::map<std::string, std::string> files;
  for (const auto& e : fs::recursive_directory_iterator(dir))
    if (e.is_regular_file()) files[fs::relative(e.path(), dir).string()] = read_text(e.path());
  return files;
}

TEST_CASE("grade: a class graded as shards and merged equals one run over the class") {
  const fs::path dir = fresh_dir("grade_shards");
  const fs::path cls = dir / "class";
  fs::create_directories(cls);
  for (const char* s : {"alice_correct", "bob_reflection", "carol_syntax", "erin_no_global_ambient",
                        "grace_no_emission"})
    fs::copy(kSubmissions / s, cls / s);
  const auto grade = [&](const fs::path& out, const std::string& more) {
    const CommandResult r =
        run_glconform("grade " + q(cls) + " --rubric " + q(kRubric) + " --out " + q(out) + more);
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
  };
  grade(dir / "whole", "");
  std::set<std::string> graded;
  std::size_t rows = 0;
  for (int i = 1; i <= 3; ++i) {
    const fs::path out = dir / ("shard" + std::to_string(i));
    grade(out, " --shard " + std::to_string(i) + "/3");
    for (const auto& [id, row] : csv_by_student(out / "class.csv")) {
      CHECK(graded.insert(id).second);  // no student in two shards
      ++rows;
    }
  }
  CHECK(rows == 5);  // and none in no shard

  const std::string shards = q(dir / "shard1") + " " + q(dir / "shard2") + " " + q(dir / "shard3");
  const CommandResult merged =
      run_glconform("merge " + shards + " --rubric " + q(kRubric) + " --out " + q(dir / "merged"));
  INFO(merged.output);
  REQUIRE(merged.exit_code == 0);
  CHECK_THAT(merged.output, Catch::Contains("5 students from 3 shards"));
  CHECK(read_text(dir / "merged/class.csv") == read_text(dir / "whole/class.csv"));
  CHECK(read_text(dir / "merged/grade.json") == read_text(dir / "whole/grade.json"));
  CHECK(read_text(dir / "merged/index.html") == read_text(dir / "whole/index.html"));
  // What each student is handed is the same whichever way the class was graded.
  const auto whole = tree(dir / "whole/students");
  const auto joined = tree(dir / "merged/students");
  REQUIRE(whole.size() == joined.size());
  for (const auto& [path, bytes] : whole) {
    INFO(path);
    if (path.ends_with("results.json")) continue;  // holds the time it took
    REQUIRE(joined.count(path) == 1);
    CHECK(joined.at(path) == bytes);
  }

  // Not the shards of one class: refused with exit 2, nothing written.
  const auto refused = [&](const std::string& args, const std::string& message) {
    const CommandResult r = run_glconform("merge " + args + " --out " + q(dir / "refused"));
    INFO(args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK_THAT(r.output, Catch::Contains(message));
    CHECK(!fs::exists(dir / "refused"));
  };
  refused(q(dir / "shard1") + " " + q(dir / "shard2") + " --rubric " + q(kRubric),
          "shard 3 of 3 missing");
  refused(shards + " " + q(dir / "shard2") + " --rubric " + q(kRubric), "given twice");
  refused(shards, "class folders need --rubric");
  refused(q(dir / "shard1") + " " + q(dir / "whole") + " --rubric " + q(kRubric),
          "not the shards of one split");
  const CommandResult bad = run_glconform("grade " + q(cls) + " --rubric " + q(kRubric) +
                                          " --out " + q(dir / "bad") + " --shard 4/3");
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.output, Catch::Contains("--shard must be I/N with 1 <= I <= N"));
}

}  // namespace
}  // namespace glc::test
