// The GL entry points the replay uses, fetched from the current context's loader
// (OSMesaGetProcAddress or eglGetProcAddress) rather than linked: libOSMesa and libOpenGL both
// export gl* symbols, and a call that reached the wrong one would silently do nothing.
#pragma once

#include <string>

#define GL_GLEXT_PROTOTYPES  // declarations only, for decltype below; nothing links against them
#include <GL/gl.h>
#include <GL/glext.h>

namespace glc {

// One table: the legacy GL 1.x calls the replay makes, the framebuffer-object calls it renders
// through, the GL 2.0 shader calls of the GLSL backends, and the vertex-array, buffer-object
// (GL 1.5) and display-list calls of the submit paths (gl_submit.h).
// clang-format off
#define GLC_GL_FUNCTIONS(X)                                                         \
  X(glGetError) X(glGetString) X(glEnable)                                          \
  X(glDisable) X(glViewport) X(glClearColor)                                        \
  X(glClearDepth) X(glClear) X(glDepthRange)                                        \
  X(glDepthFunc) X(glMatrixMode) X(glLoadMatrixf)                                   \
  X(glLightf) X(glLightfv) X(glMaterialf)                                           \
  X(glMaterialfv) X(glLightModelfv) X(glLightModeli)                                \
  X(glColorMaterial) X(glShadeModel) X(glFrontFace)                                 \
  X(glCullFace) X(glBegin) X(glEnd)                                                 \
  X(glColor4f) X(glNormal3f) X(glVertex4f)                                          \
  X(glFinish) X(glPixelStorei) X(glReadPixels)                                      \
  X(glGenFramebuffers) X(glBindFramebuffer) X(glDeleteFramebuffers)                 \
  X(glGenRenderbuffers) X(glBindRenderbuffer) X(glDeleteRenderbuffers)              \
  X(glRenderbufferStorage) X(glFramebufferRenderbuffer) X(glCheckFramebufferStatus) \
  X(glCreateShader) X(glShaderSource) X(glCompileShader)                            \
  X(glGetShaderiv) X(glGetShaderInfoLog) X(glDeleteShader)                          \
  X(glCreateProgram) X(glAttachShader) X(glLinkProgram)                             \
  X(glGetProgramiv) X(glGetProgramInfoLog) X(glUseProgram)                          \
  X(glDeleteProgram) X(glGetUniformLocation) X(glUniform1i)                         \
  X(glEnableClientState) X(glDisableClientState) X(glVertexPointer)                 \
  X(glNormalPointer) X(glColorPointer) X(glDrawArrays)                              \
  X(glDrawElements) X(glGenBuffers) X(glBindBuffer)                                 \
  X(glBufferData) X(glDeleteBuffers) X(glGenLists)                                  \
  X(glNewList) X(glEndList) X(glCallList)                                           \
  X(glDeleteLists)
// clang-format on

struct GlApi {
#define GLC_GL_MEMBER(name) decltype(&::name) name = nullptr;
  GLC_GL_FUNCTIONS(GLC_GL_MEMBER)
#undef GLC_GL_MEMBER
};

using GlProcLoader = void* (*)(const char* name);

// Fills every entry; framebuffer calls fall back to their EXT_framebuffer_object names.
// Returns the name of the first entry point the loader lacks, or "" when all were found.
std::string load_gl_api(GlProcLoader loader, GlApi& api);

// "GL_INVALID_VALUE" for GL_INVALID_VALUE, "GL error 0x...." for codes GL 2.1 does not define.
std::string gl_error_name(GLenum error);

}  // namespace glc
