#include "harness/case/case_writer.h"

#include <catch2/catch.hpp>

namespace glc {
namespace {

TEST_CASE("case numbers are the shortest text that reads back as the same double") {
  CHECK(format_case_number(0.5) == "0.5");
  CHECK(format_case_number(0.1) == "0.1");
  CHECK(format_case_number(128) == "128");
  CHECK(format_case_number(-0.0) == "0");
  CHECK(format_case_number(1e-3) == "0.001");
  CHECK(std::stod(format_case_number(0.1 + 0.2)) == 0.1 + 0.2);
  CHECK_THROWS(format_case_number(std::numeric_limits<double>::infinity()));
}

TEST_CASE("a written case tree reads back as the same tree") {
  CaseNode doc = CaseNode::mapping();
  doc.set("description", CaseNode::string("a \"quoted\" text: with colon\nand a line"));
  doc.set("size", CaseNode::numbers({32, 48}));
  CaseNode lights = CaseNode::sequence();
  CaseNode light = CaseNode::mapping();
  light.set("index", CaseNode::integer(3));
  light.set("position", CaseNode::numbers({0, 0, 1.5, 1}));
  light.set("spot_cutoff", CaseNode::number(0));
  lights.push(light);
  doc.set("lights", lights);
  CaseNode cm = CaseNode::mapping(true);
  cm.set("face", CaseNode::word("back"));
  doc.set("color_material", cm);
  doc.set("enable", CaseNode::sequence(true));
  CaseNode draws = CaseNode::sequence();
  CaseNode draw = CaseNode::mapping();
  CaseNode vertices = CaseNode::sequence();
  CaseNode v = CaseNode::mapping(true);
  v.set("position", CaseNode::numbers({-0.5, 0.25, 0}));
  vertices.push(v);
  draw.set("primitive", CaseNode::word("triangles"));
  draw.set("vertices", vertices);
  draws.push(draw);
  doc.set("draws", draws);

  const std::string text = write_case_yaml(doc, "line one\n\nline three");
  CHECK(text.starts_with("# line one\n#\n# line three\ndescription: "));
  CHECK(text.find("size: [32, 48]\n") != std::string::npos);
  CHECK(text.find("lights:\n  - index: 3\n    position: [0, 0, 1.5, 1]\n") != std::string::npos);
  CHECK(text.find("color_material: {face: back}\n") != std::string::npos);
  CHECK(text.find("enable: []\n") != std::string::npos);
  const CaseNode back = read_case_tree(text);
  CHECK(back == doc);
}

TEST_CASE("reading a tree keeps what it needs to write the case again") {
  const CaseNode doc = read_case_tree("a: [1, 2]\nb:\n  c: text with spaces\n");
  REQUIRE(doc.find("a"));
  CHECK(doc.find("a")->flow);
  CHECK(doc.find("b")->find("c")->text == "text with spaces");
  CHECK(write_case_yaml(doc) == "a: [1, 2]\nb:\n  c: \"text with spaces\"\n");
  CHECK_THROWS(read_case_tree("a: [1, 2"));
}

}  // namespace
}  // namespace glc
