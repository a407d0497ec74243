// glconform view CASE [--backend B] [--diff] [--frames N] [--screenshot OUT.png]
//
// An interactive window showing the case as the chosen backend renders it, reloaded whenever
// the file changes on disk (its modification time is polled every frame). Keys: 1-9 and 0 (the
// tenth) choose the backend (the list is printed on stderr), D toggles the diff against the double
// reference of the same shading, Esc quits. Exit 0 on quit or after --frames; 2 for bad input (a
// bad case at start-up, a bad option); 3 when there is no display to open a window on.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>

#include <cstdio>
#include <stdexcept>

#include "harness/backends/catalog.h"
#include "harness/cli/cli.h"
#include "harness/cli/view_options.h"
#include "harness/image/png_io.h"
#include "harness/view/view_session.h"
#include "harness/view/view_window.h"

namespace glc {
namespace {

constexpr int kOk = 0, kBadInput = 2, kNoDisplay = 3;
constexpr double kFrameSeconds = 1.0 / 30;  // how often the file is polled when idle

constexpr const char* kUsage =
    "usage: glconform view CASE [--backend B] [--diff] [--frames N] [--screenshot OUT.png]";

void print_keys() {
  std::fprintf(stderr, "view: keys: ");
  const auto& names = known_backend_names();
  for (std::size_t i = 0; i < names.size() && i < 10; ++i)
    std::fprintf(stderr, "%zu %s, ", (i + 1) % 10, names[i].c_str());
  std::fprintf(stderr, "D diff against the reference, Esc quit\n");
}

void on_key(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  auto* session = static_cast<ViewSession*>(glfwGetWindowUserPointer(window));
  const auto& names = known_backend_names();
  if (key == GLFW_KEY_ESCAPE) {
    glfwSetWindowShouldClose(window, GLFW_TRUE);
  } else if (key == GLFW_KEY_D) {
    session->toggle_diff();
  } else if (key >= GLFW_KEY_0 && key <= GLFW_KEY_9) {
    // 1 is the first name, 9 the ninth, 0 the tenth, as on the keyboard's row.
    const std::size_t i = key == GLFW_KEY_0 ? 9 : static_cast<std::size_t>(key - GLFW_KEY_1);
    if (i < names.size()) session->set_backend(names[i]);
  }
}

int run_window(const ViewOptions& options, ViewSession& session) {
  session.update();
  ViewWindow window(session.shown().width, session.shown().height, session.title());
  glfwSetWindowUserPointer(window.handle(), &session);
  glfwSetKeyCallback(window.handle(), on_key);
  print_keys();
  for (int frame = 1; !glfwWindowShouldClose(window.handle()); ++frame) {
    session.poll_file();
    session.update();
    window.set_title(session.title());
    window.draw(session.shown());
    if (options.frames && frame >= *options.frames) break;
    window.present();
    glfwWaitEventsTimeout(kFrameSeconds);
  }
  if (!options.screenshot.empty()) {
    window.draw(session.shown());
    write_png(options.screenshot, window.read_back());
  }
  return kOk;
}

}  // namespace

int cmd_view(const Args& args) {
  ViewOptions options;
  try {
    options = parse_view_options(args);
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "glconform view: %s\n%s\n", e.what(), kUsage);
    return kBadInput;
  }
  try {
    ViewSession session(options.case_path, options.backend, stderr);
    if (options.diff) session.toggle_diff();
    if (!has_display()) throw NoDisplay("no display (set DISPLAY or run under xvfb-run)");
    return run_window(options, session);
  } catch (const CaseError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return kBadInput;
  } catch (const NoDisplay& e) {
    std::fprintf(stderr, "glconform view: %s\n", e.what());
    return kNoDisplay;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "glconform view: %s\n", e.what());
    return 1;
  }
}

}  // namespace glc
