#include "harness/backends/osmesa_context.h"

#include <cstdlib>
#include <mutex>
#include <vector>

#include <GL/osmesa.h>

#include "harness/backends/context_reuse.h"
#include "harness/backends/dynamic_library.h"

namespace glc {
namespace {

struct OsmesaLibrary {
  DynamicLibrary library{{"libOSMesa.so.8", "libOSMesa.so"}};
  decltype(&::OSMesaCreateContextAttribs) create_context_attribs = nullptr;
  decltype(&::OSMesaMakeCurrent) make_current = nullptr;
  decltype(&::OSMesaDestroyContext) destroy_context = nullptr;
  decltype(&::OSMesaGetProcAddress) get_proc_address = nullptr;
  bool complete = false;

  OsmesaLibrary() {
    complete = library.bind("OSMesaCreateContextAttribs", create_context_attribs) &&
               library.bind("OSMesaMakeCurrent", make_current) &&
               library.bind("OSMesaDestroyContext", destroy_context) &&
               library.bind("OSMesaGetProcAddress", get_proc_address);
  }
};

const OsmesaLibrary& osmesa() {
  static const OsmesaLibrary lib;
  return lib;
}

void* osmesa_proc(const char* name) {
  return reinterpret_cast<void*>(osmesa().get_proc_address(name));
}

// Contexts kept for the next render of this process (context_reuse.h), by driver and sharing.
struct KeptContext {
  OSMesaContext context = nullptr;
  GalliumDriver driver = GalliumDriver::llvmpipe;
  bool shared = false;
};

std::mutex kept_mutex;
std::vector<KeptContext> kept_contexts;

OSMesaContext take_kept(GalliumDriver driver, bool shared) {
  const std::lock_guard<std::mutex> lock(kept_mutex);
  for (auto it = kept_contexts.begin(); it != kept_contexts.end(); ++it) {
    if (it->driver != driver || it->shared != shared) continue;
    const OSMesaContext c = it->context;
    kept_contexts.erase(it);
    return c;
  }
  return nullptr;
}

class OsmesaContext final : public GlContext {
 public:
  OsmesaContext(OSMesaContext context, int width, int height, GalliumDriver driver, bool shared)
      : context_(context),
        buffer_(static_cast<std::size_t>(width) * height * 4),
        driver_(driver),
        shared_(shared) {}
  // With contexts kept, the context goes back to its initial state and waits for the next
  // render; otherwise (or when the reset failed) it is destroyed.
  ~OsmesaContext() override {
    if (contexts_kept() && restore_initial_state(osmesa_proc)) {
      osmesa().make_current(nullptr, nullptr, 0, 0, 0);  // the buffer goes with this object
      const std::lock_guard<std::mutex> lock(kept_mutex);
      kept_contexts.push_back({context_, driver_, shared_});
      return;
    }
    osmesa().destroy_context(context_);
  }

  bool make_current(int width, int height) {
    return osmesa().make_current(context_, buffer_.data(), GL_UNSIGNED_BYTE, width, height);
  }
  std::optional<RenderFailure> load() { return load_entry_points(osmesa_proc); }

 private:
  OSMesaContext context_;
  std::vector<unsigned char> buffer_;  // the default framebuffer OSMesa insists on
  GalliumDriver driver_;
  bool shared_;
};

// A kept context made current on a framebuffer of another size: the viewport and scissor box
// a fresh context would have (spec 2.11.1, 4.1.2: the window's size when first made current).
void set_window_rectangles(int width, int height) {
  using Rect = void (*)(GLint, GLint, GLsizei, GLsizei);
  const auto viewport = reinterpret_cast<Rect>(osmesa_proc("glViewport"));
  const auto scissor = reinterpret_cast<Rect>(osmesa_proc("glScissor"));
  if (viewport) viewport(0, 0, width, height);
  if (scissor) scissor(0, 0, width, height);
}

// Gallium reads GALLIUM_DRIVER when the first context of the process is made; setting it later
// changes nothing, which the renderer check below then reports.
void choose_driver_for_process(GalliumDriver driver) {
  static bool first_context = true;
  if (!first_context) return;
  first_context = false;
  setenv("GALLIUM_DRIVER", gallium_driver_name(driver), 1);
}

// The context every shared context shares its objects with: made once per process, never
// current and never destroyed, so the objects outlive each render's context. nullptr when it
// cannot be made (then a shared context shares nothing).
OSMesaContext share_root(const int* attribs) {
  static const OSMesaContext root = osmesa().create_context_attribs(attribs, nullptr);
  return root;
}

}  // namespace

const char* gallium_driver_name(GalliumDriver driver) {
  return driver == GalliumDriver::softpipe ? "softpipe" : "llvmpipe";
}

ContextOrFailure create_osmesa_context(GalliumDriver driver, int width, int height, bool shared) {
  using Kind = RenderFailure::Kind;
  const OsmesaLibrary& lib = osmesa();
  if (!lib.library.loaded()) return context_failure(Kind::not_supported, lib.library.error());
  if (!lib.complete)
    return context_failure(Kind::not_supported, "libOSMesa lacks OSMesaCreateContextAttribs");
  choose_driver_for_process(driver);
  // GL 2.1 compatibility: llvmpipe answers 4.5 compat and softpipe 3.3 compat, both with every
  // 2.1 entry point (docs/mesa-notes.md); asking for more than softpipe has returns NULL.
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         24,
                         OSMESA_STENCIL_BITS,
                         8,
                         OSMESA_PROFILE,
                         OSMESA_COMPAT_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         2,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         1,
                         0};
  const OSMesaContext reused = contexts_kept() ? take_kept(driver, shared) : nullptr;
  OSMesaContext raw =
      reused ? reused : lib.create_context_attribs(attribs, shared ? share_root(attribs) : nullptr);
  if (raw == nullptr)
    return context_failure(Kind::not_supported,
                           "OSMesaCreateContextAttribs gave no GL 2.1 compatibility context");
  auto context = std::make_unique<OsmesaContext>(raw, width, height, driver, shared);
  if (!context->make_current(width, height))
    return context_failure(Kind::not_supported, "OSMesaMakeCurrent failed");
  if (auto failure = context->load()) return {nullptr, failure};
  if (reused) set_window_rectangles(width, height);
  if (contexts_kept()) save_initial_state(osmesa_proc);
  const std::string renderer = context->renderer();
  if (renderer.rfind(gallium_driver_name(driver), 0) != 0)
    return context_failure(Kind::not_supported,
                           std::string("asked for ") + gallium_driver_name(driver) + ", got '" +
                               renderer +
                               "': Gallium chooses its driver once per process, so render this "
                               "backend in a process of its own (isolated_render.h)");
  return {std::move(context), std::nullopt};
}

}  // namespace glc
