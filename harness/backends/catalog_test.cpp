// The backend catalog: the built-in rows decide what the suite did before there was a catalog
// (names, default comparisons, modelling references, what each can render), and a toy backend
// is one row plus its implementation. The child environments a row gives are tested in
// harness/isolation/isolated_render_test.cpp.
#include "harness/backends/catalog.h"

#include <algorithm>

#include <catch2/catch.hpp>

namespace glc {
namespace {

using Pairs = std::vector<std::pair<std::string, std::string>>;

TEST_CASE("the built-in catalog lists the names of docs/case-format.md in report order") {
  CHECK(known_backend_names() ==
        std::vector<std::string>{"reference", "reference-phong", "reference-float",
                                 "reference-phong-float", "osmesa", "osmesa-softpipe", "egl",
                                 "glsl-gouraud", "glsl-phong", "glsl-phong-builtins"});
  CHECK(known_backend_list().find("glsl-phong, glsl-phong-builtins, glsl:VERT,FRAG") !=
        std::string::npos);
  for (const std::string& name : known_backend_names()) {
    INFO(name);
    REQUIRE(find_backend(name));
    CHECK(find_backend(name)->name == name);
    CHECK(make_backend(name)->name() == name);
  }
  REQUIRE(find_backend("glsl:a.vert,b.frag"));
  CHECK(find_backend("glsl:a.vert,b.frag")->user_shaders);
  CHECK(make_backend("glsl:a.vert,b.frag")->name() == "glsl:a.vert,b.frag");
  CHECK_FALSE(find_backend("glsl:a.vert"));
  CHECK_FALSE(find_backend("osmesa-llvmpipe"));
  CHECK_FALSE(make_backend("osmesa-llvmpipe"));
}

TEST_CASE("a case that states no comparison compares every Mesa path with its reference") {
  CHECK(default_comparisons(false) == Pairs{{"reference", "osmesa"},
                                            {"reference", "egl"},
                                            {"reference", "glsl-gouraud"},
                                            {"reference", "osmesa-softpipe"},
                                            {"reference-phong", "glsl-phong"},
                                            {"reference-phong", "glsl-phong-builtins"}});
  // Only the reference renders the reflection model: float against double.
  CHECK(default_comparisons(true) ==
        Pairs{{"reference", "reference-float"}, {"reference-phong", "reference-phong-float"}});
}

TEST_CASE("each backend is modelled by the reference of its shading and coverage rules") {
  const auto model = [](const char* name) {
    const ModellingReference m = modelling_reference(name);
    return m.backend + (m.softpipe_coverage ? "[softpipe]" : "");
  };
  CHECK(model("reference") == "reference");
  CHECK(model("reference-phong") == "reference-phong");
  CHECK(model("reference-float") == "reference");
  CHECK(model("reference-phong-float") == "reference-phong");
  CHECK(model("osmesa") == "reference");
  CHECK(model("osmesa-softpipe") == "reference[softpipe]");
  CHECK(model("egl") == "reference");
  CHECK(model("glsl-gouraud") == "reference");
  CHECK(model("glsl-phong") == "reference-phong");
  CHECK(model("glsl-phong-builtins") == "reference-phong");
  CHECK(model("glsl:a,b") == "reference");
}

TEST_CASE("only the reference and users' shaders render the reflection specular model") {
  for (const char* name : {"reference", "reference-phong-float", "glsl:a,b"}) {
    INFO(name);
    CHECK_FALSE(cannot_render(name, true));
  }
  CHECK(cannot_render("osmesa", true) ==
        "osmesa cannot render specular_model: reflection (GL uses the half vector, spec 2.14.1)");
  CHECK_FALSE(cannot_render("osmesa", false));
  CHECK(cannot_render("nosuch", false) ==
        "unknown backend 'nosuch' (known: " + known_backend_list() + ")");
  // A path holding a comma cannot be named in glsl:VERT,FRAG: say so, not "unknown".
  CHECK(unknown_backend("glsl:Smith, Jo/a.vert,Smith, Jo/a.frag")
            .starts_with("'glsl:Smith, Jo/a.vert,Smith, Jo/a.frag' is no shader pair: write "
                         "glsl:VERTEX_FILE,FRAGMENT_FILE with exactly one comma"));
  const BackendVocabulary& v = backend_vocabulary();
  CHECK(std::equal(known_backend_names().begin(), known_backend_names().end(), v.names.begin()));
  CHECK(v.renders_reflection("reference-float"));
  CHECK_FALSE(v.renders_reflection("glsl-phong"));
  CHECK_FALSE(v.renders_reflection("glsl-phong-builtins"));
  CHECK(v.renders_reflection("glsl:a,b"));
}

TEST_CASE("the fixed-function GL backends take a submit path as NAME@PATH") {
  CHECK(submit_variant_names() ==
        std::vector<std::string>{"osmesa@arrays", "osmesa@vbo", "osmesa@display_list",
                                 "osmesa-softpipe@arrays", "osmesa-softpipe@vbo",
                                 "osmesa-softpipe@display_list", "egl@arrays", "egl@vbo",
                                 "egl@display_list"});
  // The fixed names are as before; the case loader's vocabulary knows the variants too.
  CHECK(known_backend_names().size() == 10);
  std::vector<std::string> all = known_backend_names();
  all.insert(all.end(), submit_variant_names().begin(), submit_variant_names().end());
  CHECK(backend_vocabulary().names == all);
  for (const std::string& name : submit_variant_names()) {
    INFO(name);
    const CatalogRow* row = find_backend(name);
    REQUIRE(row);
    CHECK(row->name == name.substr(0, name.find('@')));
    CHECK(row->kind == BackendKind::mesa_fixed_function);
    CHECK(make_backend(name)->name() == name);
    CHECK(backend_vocabulary().knows(name));
    CHECK_FALSE(backend_vocabulary().renders_reflection(name));
    CHECK(cannot_render(name, true) == name + " " + kReflectionNotSupported);
    CHECK_FALSE(cannot_render(name, false, {"fixed-function"}));
  }
  // A variant is judged against the reference that judges its plain name.
  CHECK(modelling_reference("osmesa-softpipe@vbo").backend == "reference");
  CHECK(modelling_reference("osmesa-softpipe@vbo").softpipe_coverage);
  CHECK_FALSE(modelling_reference("egl@display_list").softpipe_coverage);
  // The split of smooth quads is the driver's on the path (docs/mesa-notes.md "Submit paths").
  using D = QuadDiagonal;
  for (const char* backend : {"osmesa", "egl"}) {
    INFO(backend);
    const std::string b = backend;
    CHECK(modelling_reference(b).smooth_quad_diagonal == D::v0_v2);
    CHECK(modelling_reference(b + "@arrays").smooth_quad_diagonal == D::v0_v2);
    CHECK(modelling_reference(b + "@vbo").smooth_quad_diagonal == D::v1_v3);
    CHECK(modelling_reference(b + "@display_list").smooth_quad_diagonal == D::v1_v3);
  }
  for (const char* softpipe : {"osmesa-softpipe", "osmesa-softpipe@arrays", "osmesa-softpipe@vbo",
                               "osmesa-softpipe@display_list"}) {
    INFO(softpipe);
    CHECK(modelling_reference(softpipe).softpipe_coverage);
    CHECK(modelling_reference(softpipe).smooth_quad_diagonal == D::v1_v3);
  }
  CHECK(modelling_reference("osmesa@arrays").backend == "reference");
  CHECK_FALSE(modelling_reference("osmesa@arrays").softpipe_coverage);
  for (const char* immediate : {"reference", "reference-float", "glsl-gouraud", "glsl-phong"})
    CHECK(modelling_reference(immediate).smooth_quad_diagonal == D::v0_v2);
  CHECK(known_backend_list().ends_with(
      "glsl-phong-builtins, glsl:VERT,FRAG, osmesa@PATH, osmesa-softpipe@PATH, egl@PATH (PATH: "
      "arrays, vbo, display_list)"));
}

TEST_CASE("a bad submit path or a backend that takes none is refused with the reason") {
  for (const char* bad : {"osmesa@immediate", "osmesa@strips", "glsl-phong@vbo", "reference@arrays",
                          "nosuch@vbo", "osmesa@vbo@vbo", "@vbo"}) {
    INFO(bad);
    CHECK_FALSE(find_backend(bad));
    CHECK_FALSE(make_backend(bad));
    CHECK_FALSE(backend_vocabulary().knows(bad));
  }
  CHECK(unknown_backend("osmesa@immediate") ==
        "'osmesa@immediate': immediate mode is the plain name 'osmesa'");
  CHECK(unknown_backend("osmesa@strips") ==
        "'osmesa@strips': unknown submit path 'strips' (known: arrays, vbo, display_list; the "
        "plain name 'osmesa' is immediate mode)");
  CHECK(unknown_backend("glsl-phong@vbo") ==
        "'glsl-phong@vbo': glsl-phong takes no submit path (the backends that do: osmesa, "
        "osmesa-softpipe, egl)");
  CHECK(unknown_backend("nosuch@vbo") ==
        "'nosuch@vbo': unknown backend 'nosuch' (the backends that do: osmesa, osmesa-softpipe, "
        "egl)");
  CHECK(cannot_render("glsl-phong@vbo", false) == unknown_backend("glsl-phong@vbo"));
}

// A toy backend: every pixel the clear colour. Its implementation and its row are all it takes.
class ClearOnlyBackend : public Backend {
 public:
  std::string name() const override { return "toy-clear"; }
  RenderResult render(const Scene& scene) override {
    RenderResult r;
    r.image = Image(scene.width, scene.height);
    for (std::size_t i = 0; i < r.image->rgba8.size(); ++i)
      r.image->rgba8[i] = static_cast<std::uint8_t>(scene.clear_color[i % 4] * 255 + 0.5);
    r.renderer = "toy";
    return r;
  }
};

std::unique_ptr<Backend> make_clear_only(const BackendRequest&) {
  return std::make_unique<ClearOnlyBackend>();
}

TEST_CASE("adding a backend is one catalog row plus its implementation") {
  std::vector<CatalogRow> rows = builtin_backends().rows();
  rows.push_back({.name = "toy-clear",
                  .what = "every pixel the clear colour",
                  .capabilities = {"double-precision"},
                  .modelled_by = "reference",
                  .default_comparison = DefaultComparison::every_case,
                  .default_order = 7,
                  .make = make_clear_only});
  const BackendCatalog catalog(rows);
  REQUIRE(catalog.find("toy-clear"));
  CHECK(catalog.names().back() == "toy-clear");
  CHECK(catalog.name_list().find("glsl-phong-builtins, toy-clear, glsl:VERT,FRAG") !=
        std::string::npos);
  CHECK(catalog.vocabulary().knows("toy-clear"));
  CHECK_FALSE(catalog.vocabulary().renders_reflection("toy-clear"));
  CHECK(catalog.cannot_render("toy-clear", true).has_value());
  CHECK(catalog.default_comparisons(false).back() ==
        std::pair<std::string, std::string>{"reference", "toy-clear"});
  CHECK(catalog.modelling_reference("toy-clear").backend == "reference");
  Scene scene;
  scene.width = scene.height = 2;
  scene.clear_color = {1, 0.5, 0, 1};
  const RenderResult r = catalog.make({"toy-clear"})->render(scene);
  REQUIRE(r.image);
  CHECK(std::vector<int>(r.image->rgba8.begin(), r.image->rgba8.begin() + 4) ==
        std::vector<int>{255, 128, 0, 255});
  // The program's own catalog is untouched.
  CHECK_FALSE(find_backend("toy-clear"));
  // Two rows may not claim the same place among the default comparisons.
  rows.back().default_order = 1;
  CHECK_THROWS_AS(BackendCatalog(rows), std::logic_error);
}

}  // namespace
}  // namespace glc
