#include "harness/backends/egl_context.h"

#include <cstdio>
#include <map>
#include <mutex>
#include <utility>
#include <vector>

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include "harness/backends/context_reuse.h"
#include "harness/backends/dynamic_library.h"

namespace glc {
namespace {

struct EglLibrary {
  DynamicLibrary library{{"libEGL.so.1", "libEGL.so"}};
  decltype(&::eglGetProcAddress) get_proc_address = nullptr;
  decltype(&::eglGetPlatformDisplay) get_platform_display = nullptr;
  decltype(&::eglInitialize) initialize = nullptr;
  decltype(&::eglTerminate) terminate = nullptr;
  decltype(&::eglBindAPI) bind_api = nullptr;
  decltype(&::eglChooseConfig) choose_config = nullptr;
  decltype(&::eglCreateContext) create_context = nullptr;
  decltype(&::eglDestroyContext) destroy_context = nullptr;
  decltype(&::eglMakeCurrent) make_current = nullptr;
  decltype(&::eglGetError) get_error = nullptr;
  bool complete = false;

  EglLibrary() {
    complete =
        library.bind("eglGetProcAddress", get_proc_address) &&
        library.bind("eglGetPlatformDisplay", get_platform_display) &&
        library.bind("eglInitialize", initialize) && library.bind("eglTerminate", terminate) &&
        library.bind("eglBindAPI", bind_api) && library.bind("eglChooseConfig", choose_config) &&
        library.bind("eglCreateContext", create_context) &&
        library.bind("eglDestroyContext", destroy_context) &&
        library.bind("eglMakeCurrent", make_current) && library.bind("eglGetError", get_error);
  }
};

const EglLibrary& egl() {
  static const EglLibrary lib;
  return lib;
}

void* egl_proc(const char* name) {
  return reinterpret_cast<void*>(egl().get_proc_address(name));
}

std::string egl_failure(const char* call) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "%s failed (EGL error 0x%04x)", call, egl().get_error());
  return buf;
}

// Contexts kept for the next render of this process (context_reuse.h), by display.
std::mutex kept_mutex;
std::vector<std::pair<EGLDisplay, EGLContext>> kept_contexts;

EGLContext take_kept(EGLDisplay display) {
  const std::lock_guard<std::mutex> lock(kept_mutex);
  for (auto it = kept_contexts.begin(); it != kept_contexts.end(); ++it) {
    if (it->first != display) continue;
    const EGLContext c = it->second;
    kept_contexts.erase(it);
    return c;
  }
  return EGL_NO_CONTEXT;
}

class EglContext final : public GlContext {
 public:
  EglContext(EGLDisplay display, EGLContext context) : display_(display), context_(context) {}
  // The display stays initialized (initialized_display), so the next render reuses the driver
  // it loaded. With contexts kept, the context goes back to its initial state and waits for the
  // next render; otherwise (or when the reset failed) it is destroyed.
  ~EglContext() override {
    const bool keep = contexts_kept() && restore_initial_state(egl_proc);
    egl().make_current(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
    if (!keep) {
      egl().destroy_context(display_, context_);
      return;
    }
    const std::lock_guard<std::mutex> lock(kept_mutex);
    kept_contexts.emplace_back(display_, context_);
  }
  std::optional<RenderFailure> load() { return load_entry_points(egl_proc); }

 private:
  EGLDisplay display_;
  EGLContext context_;
};

// The display of device `index` (EGL_EXT_device_enumeration), or the surfaceless platform.
std::optional<EGLDisplay> open_display(std::optional<int> index, std::string& why) {
  const EglLibrary& lib = egl();
  if (!index) {
    EGLDisplay d =
        lib.get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (d == EGL_NO_DISPLAY) why = egl_failure("eglGetPlatformDisplay(SURFACELESS_MESA)");
    return d == EGL_NO_DISPLAY ? std::nullopt : std::optional<EGLDisplay>(d);
  }
  auto query_devices =
      reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(lib.get_proc_address("eglQueryDevicesEXT"));
  if (query_devices == nullptr) {
    why = "EGL_EXT_device_enumeration is not available";
    return std::nullopt;
  }
  EGLint count = 0;
  std::vector<EGLDeviceEXT> devices(16);
  if (!query_devices(static_cast<EGLint>(devices.size()), devices.data(), &count) || *index < 0 ||
      *index >= count) {
    why = "no EGL device " + std::to_string(*index) + " (this machine has " +
          std::to_string(count) + ")";
    return std::nullopt;
  }
  EGLDisplay d = lib.get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[*index], nullptr);
  if (d == EGL_NO_DISPLAY) why = egl_failure("eglGetPlatformDisplay(DEVICE_EXT)");
  return d == EGL_NO_DISPLAY ? std::nullopt : std::optional<EGLDisplay>(d);
}

// open_display and eglInitialize, once per device for the process: EGL gives the same display
// again for the same platform and device, and eglTerminate would unload the driver that the
// next render loads again.
std::optional<EGLDisplay> initialized_display(std::optional<int> device, std::string& why) {
  static std::mutex mutex;
  static std::map<int, EGLDisplay> initialized;  // -1: the surfaceless platform
  const std::lock_guard<std::mutex> lock(mutex);
  const int key = device.value_or(-1);
  if (auto found = initialized.find(key); found != initialized.end()) return found->second;
  const std::optional<EGLDisplay> display = open_display(device, why);
  if (!display) return std::nullopt;
  EGLint major = 0, minor = 0;
  if (!egl().initialize(*display, &major, &minor)) {
    why = egl_failure("eglInitialize");
    return std::nullopt;
  }
  initialized.emplace(key, *display);
  return display;
}

}  // namespace

ContextOrFailure create_egl_context(std::optional<int> device) {
  using Kind = RenderFailure::Kind;
  const EglLibrary& lib = egl();
  if (!lib.library.loaded()) return context_failure(Kind::not_supported, lib.library.error());
  if (!lib.complete) return context_failure(Kind::not_supported, "libEGL lacks EGL 1.5 calls");
  std::string why;
  const std::optional<EGLDisplay> display = initialized_display(device, why);
  if (!display) return context_failure(Kind::not_supported, why);
  if (!lib.bind_api(EGL_OPENGL_API))
    return context_failure(Kind::not_supported, egl_failure("eglBindAPI(EGL_OPENGL_API)"));
  // No surface type (an FBO is drawn into) and 8 alpha bits asked for explicitly: otherwise a
  // 10-10-10-2 config sorts first (docs/mesa-notes.md).
  const EGLint config_attribs[] = {EGL_SURFACE_TYPE, 0, EGL_RED_SIZE,        8,
                                   EGL_GREEN_SIZE,   8, EGL_BLUE_SIZE,       8,
                                   EGL_ALPHA_SIZE,   8, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                   EGL_NONE};
  EGLConfig config = nullptr;
  EGLint configs = 0;
  if (!lib.choose_config(*display, config_attribs, &config, 1, &configs) || configs == 0)
    return context_failure(Kind::not_supported, "no RGBA8 desktop-GL EGL config");
  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION,
                                    2,
                                    EGL_CONTEXT_MINOR_VERSION,
                                    1,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_COMPATIBILITY_PROFILE_BIT,
                                    EGL_NONE};
  const EGLContext reused = contexts_kept() ? take_kept(*display) : EGL_NO_CONTEXT;
  EGLContext raw = reused != EGL_NO_CONTEXT
                       ? reused
                       : lib.create_context(*display, config, EGL_NO_CONTEXT, context_attribs);
  if (raw == EGL_NO_CONTEXT)
    return context_failure(Kind::not_supported, egl_failure("eglCreateContext(2.1 compat)"));
  auto context = std::make_unique<EglContext>(*display, raw);
  if (!lib.make_current(*display, EGL_NO_SURFACE, EGL_NO_SURFACE, raw))
    return context_failure(Kind::not_supported, egl_failure("eglMakeCurrent(no surface)"));
  if (auto failure = context->load()) return {nullptr, failure};
  if (contexts_kept()) save_initial_state(egl_proc);
  return {std::move(context), std::nullopt};
}

}  // namespace glc
