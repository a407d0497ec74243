// The window of `glconform view`: GLFW with an ordinary (GLX) context that only shows images.
// Nothing is rendered in it: the image comes from a Backend, so what the window shows is what
// that backend produced, pixel for pixel (glDrawPixels at 1:1, dithering off).
#pragma once

#include <stdexcept>
#include <string>

#include "scene/image.h"

struct GLFWwindow;

namespace glc {

// No X display, or GLFW could not open a window with a GL context there.
struct NoDisplay : std::runtime_error {
  using std::runtime_error::runtime_error;
};

bool has_display();  // DISPLAY (or WAYLAND_DISPLAY) is set and not empty

class ViewWindow {
 public:
  // Throws NoDisplay.
  ViewWindow(int width, int height, const std::string& title);
  ~ViewWindow();
  ViewWindow(const ViewWindow&) = delete;
  ViewWindow& operator=(const ViewWindow&) = delete;

  GLFWwindow* handle() const { return window_; }
  void set_title(const std::string& title);  // a no-op when unchanged (each change is an event)

  // Draws `image` into the back buffer, its lower left corner at the window's, resizing the
  // window to the image first when they differ.
  void draw(const Image& image);
  // The back buffer's pixels in the region the last draw covered (GL window order).
  Image read_back() const;
  void present();  // swaps the buffers

 private:
  struct Gl;
  GLFWwindow* window_ = nullptr;
  Gl* gl_ = nullptr;
  int width_ = 0;
  int height_ = 0;
  std::string title_;
};

}  // namespace glc
