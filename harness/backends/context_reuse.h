// Keeping a GL context for the next render of the same process (a persistent worker,
// docs/workers.md). A fresh llvmpipe context costs about 5 ms to make and 30 ms more to compile
// the fixed-function shaders of its first draw (measured here on a 64 x 64 lit triangle), more
// than the render itself; a kept context keeps those compiled shaders. What a render changed
// is undone before the next: every attribute group GL 2.1 has is pushed when the render starts
// (glPushAttrib(GL_ALL_ATTRIB_BITS), glPushClientAttrib(GL_CLIENT_ALL_ATTRIB_BITS)) and popped
// when it ends, and what no group holds is set back to its initial value by hand: the matrix
// stacks (identity, depth 1), the program in use (0), the framebuffer and renderbuffer
// bindings (0) and the error flags (drained). harness/isolation/worker_pool_test.cpp checks that
// a render after another gives the bytes of a render in a fresh context.
#pragma once

#include "harness/backends/gl_api.h"

namespace glc {

// Whether contexts are kept in this process: off unless a persistent worker turns it on.
void keep_contexts(bool on);
bool contexts_kept();

// Call with the context current, fresh or just reset, before a render: saves its state.
void save_initial_state(GlProcLoader loader);
// Call with the context current after the render: back to the state save_initial_state saw.
// False when the GL reported an error doing so; then the context must not be reused.
bool restore_initial_state(GlProcLoader loader);

}  // namespace glc
