// `glconform view`: under xvfb-run the window shows exactly the backend's image (its screenshot
// equals the render, pixel for pixel, for the reference and for OSMesa through a child), without
// a display it exits 3, bad input exits 2, and the session behind the window reloads an edited
// case, keeps the last good image over a bad edit, and shows the diff heatmap on request.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <catch2/catch.hpp>

#include "harness/backends/backend.h"
#include "harness/backends/catalog.h"
#include "harness/case/load_case.h"
#include "harness/image/png_io.h"
#include "harness/view/view_session.h"
#include "tests/run_helpers.h"

namespace glc::test {
namespace {

bool have(const char* program) {
  return std::system(("command -v " + std::string(program) + " >/dev/null 2>&1").c_str()) == 0;
}

// xvfb-run -a looks for a free display from 99 upwards, and two tests starting at once under
// ctest -j can pick the same one; starting each process's search elsewhere keeps them apart.
std::string xvfb_run() {
  return "xvfb-run -a -n " + std::to_string(100 + ::getpid() % 800);
}

// Presses keys in the view's window with xdotool, each once the log shows the previous one's
// effect (renders take a while), then Esc. Run under xvfb-run.
std::string key_script(const fs::path& dir, const std::string& case_path) {
  return "log=" + (dir / "view.log").string() + "\n" +
         "wait_for() { for i in $(seq 200); do grep -q \"$1\" $log && return 0; sleep 0.1; done;"
         " return 1; }\n'" +
         std::string(GLC_PROGRAM) + "' view " + case_path + " --screenshot " +
         (dir / "keys.png").string() +
         " 2>$log &\n"
         "pid=$!\n"
         "win=$(xdotool search --sync --name 'glconform view' | head -1)\n"
         "wait_for 'view: keys:' || exit 10\n"
         "xdotool key --window $win 5; wait_for 'view: osmesa:' || exit 11\n"
         "xdotool key --window $win d; wait_for 'osmesa against reference:' || exit 12\n"
         "xdotool key --window $win 0; wait_for 'glsl-phong-builtins against reference-phong:' || "
         "exit 14\n"
         "xdotool key --window $win 9; wait_for 'glsl-phong against reference-phong:' || exit 13\n"
         "xdotool key --window $win Escape\n"
         "wait $pid\n";
}

Image rendered(const std::string& case_path, const std::string& backend) {
  const fs::path out = fs::path(case_path).replace_extension(backend + ".png");
  const CommandResult r =
      run_glconform("render " + case_path + " --backend " + backend + " -o " + out.string());
  INFO(r.output);
  REQUIRE(r.exit_code == 0);
  return read_png(out.string());
}

// What a FILE* log received.
struct Log {
  std::FILE* file = std::tmpfile();
  ~Log() { std::fclose(file); }
  std::string text() const {
    std::fflush(file);
    std::rewind(file);
    std::string out;
    for (int c; (c = std::fgetc(file)) != EOF;) out += static_cast<char>(c);
    return out;
  }
};

void rewrite(const fs::path& path, const std::string& text) {
  const fs::file_time_type before = fs::last_write_time(path);
  write_text(path, text);
  // A new modification time even where the file system's clock is coarse.
  fs::last_write_time(path, before + std::chrono::seconds(2));
}

TEST_CASE("view's screenshot under xvfb-run equals the backend's render") {
  if (!have("xvfb-run")) {
    WARN("xvfb-run is not installed: the window is not tested (Debian package xvfb)");
    return;
  }
  const fs::path dir = fresh_dir("view-screenshot");
  write_text(dir / "sphere.yaml", sphere_case());
  const std::string c = (dir / "sphere.yaml").string();
  for (const char* backend : {"reference", "osmesa"}) {
    const fs::path shot = dir / (std::string(backend) + "-window.png");
    const CommandResult r = run_glconform(
        "view " + c + " --backend " + backend + " --frames 3 --screenshot " + shot.string(),
        xvfb_run());
    INFO(backend << "\n" << r.output);
    REQUIRE(r.exit_code == 0);
    CHECK(r.output.find("1 reference, 2 reference-phong") != std::string::npos);
    const Image window = read_png(shot.string());
    const Image expected = rendered(c, backend);
    CHECK(window.width == expected.width);
    CHECK(window.height == expected.height);
    CHECK(window.rgba8 == expected.rgba8);
  }
}

TEST_CASE("view's keys choose the backend and toggle the diff") {
  if (!have("xvfb-run") || !have("xdotool")) {
    WARN(
        "xvfb-run or xdotool is not installed: the keys are not tested (Debian packages xvfb, "
        "xdotool)");
    return;
  }
  const fs::path dir = fresh_dir("view-keys");
  write_text(dir / "sphere.yaml", sphere_case());
  write_text(dir / "keys.sh", key_script(dir, (dir / "sphere.yaml").string()));
  const int status =
      std::system((xvfb_run() + " sh " + (dir / "keys.sh").string() + " >/dev/null 2>&1").c_str());
  const std::string log = read_text(dir / "view.log");
  INFO(log);
  CHECK(WEXITSTATUS(status) == 0);
  // The window showed the last key's state: the diff of glsl-phong, not its image.
  const Image shot = read_png((dir / "keys.png").string());
  CHECK(shot.rgba8 != rendered((dir / "sphere.yaml").string(), "glsl-phong").rgba8);
  CHECK(log.find("view: reference:") < log.find("view: osmesa:"));
  CHECK(log.find("view: osmesa:") < log.find("view: glsl-phong:"));
}

TEST_CASE("view without a display exits 3 and says how to get one") {
  const fs::path dir = fresh_dir("view-no-display");
  write_text(dir / "sphere.yaml", sphere_case());
  const CommandResult r = run_glconform("view " + (dir / "sphere.yaml").string() + " --frames 1",
                                        "env -u DISPLAY -u WAYLAND_DISPLAY");
  INFO(r.output);
  CHECK(r.exit_code == 3);
  CHECK(r.output.find("no display (set DISPLAY or run under xvfb-run)") != std::string::npos);
}

TEST_CASE("view refuses a bad case or a bad option with exit 2") {
  const fs::path dir = fresh_dir("view-bad");
  write_text(dir / "bad.yaml", "draws:\n  - mesh: {sphere: {radius: 1}}\nshinyness: 3\n");
  write_text(dir / "good.yaml", sphere_case());
  const std::string good = (dir / "good.yaml").string();
  struct Bad {
    std::string args;
    std::string message;
  };
  const Bad bad[] = {
      {(dir / "bad.yaml").string(), "bad.yaml:3:1: unknown key 'shinyness'"},
      {good + " --backend osmesaa", "unknown backend 'osmesaa'"},
      {good + " --frames 0", "--frames must be a whole number >= 1"},
      {"", "CASE is required"},
  };
  for (const Bad& b : bad) {
    const CommandResult r = run_glconform("view " + b.args, "env -u DISPLAY");
    INFO(b.args << "\n" << r.output);
    CHECK(r.exit_code == 2);
    CHECK(r.output.find(b.message) != std::string::npos);
  }
}

TEST_CASE("the view session reloads an edited case and keeps the last good image over a bad one") {
  const fs::path dir = fresh_dir("view-session");
  const fs::path path = dir / "sphere.yaml";
  write_text(path, sphere_case());
  const Log log;
  ViewSession session(path.string(), "reference", log.file);
  REQUIRE(session.update());
  const Image first = session.shown();
  const RenderResult direct =
      make_backend("reference")
          ->render(load_case(path.string(), "cases", backend_vocabulary()).scene);
  CHECK(first.rgba8 == direct.image->rgba8);
  session.poll_file();
  CHECK_FALSE(session.update());  // nothing changed, nothing rendered

  rewrite(path, sphere_case("clear: [0, 0, 1, 1]\n"));
  session.poll_file();
  REQUIRE(session.update());
  const Image blue = session.shown();
  CHECK(blue.rgba8 != first.rgba8);
  CHECK(blue.pixel(0, 0)[2] == 255);  // the corner shows the new clear colour
  CHECK(log.text().find("reloaded") != std::string::npos);

  rewrite(path, sphere_case("clear: [0, 0, 1]\n"));
  session.poll_file();
  CHECK_FALSE(session.update());
  CHECK(session.shown().rgba8 == blue.rgba8);
  CHECK(log.text().find("sphere.yaml:15:8:") != std::string::npos);
}

TEST_CASE("the view session shows the diff heatmap against the reference on request") {
  const fs::path dir = fresh_dir("view-diff");
  const fs::path path = dir / "sphere.yaml";
  write_text(path, sphere_case());
  const Log log;
  ViewSession session(path.string(), "reference-float", log.file);
  session.update();
  const Image image = session.shown();
  session.toggle_diff();
  CHECK(session.shown().rgba8 != image.rgba8);
  CHECK(session.title().find("[diff]") != std::string::npos);
  CHECK(log.text().find("reference-float against reference:") != std::string::npos);
  session.toggle_diff();
  CHECK(session.shown().rgba8 == image.rgba8);
}

}  // namespace
}  // namespace glc::test
