// How the replay sends one draw's geometry to GL, by the submit path a backend name carries
// (scene/backend_names.h kSubmitPaths). Every path sends the same vertices in the same order with
// the same per-vertex colour and normal, so on a conforming GL every path gives the same image
// (spec 2.8: DrawArrays and DrawElements are specified as the Begin/End sequence they replace;
// 2.9: buffer objects only change where the arrays are read from; 5.4: CallList executes the
// compiled commands as if they were issued then).
#pragma once

#include "harness/backends/gl_api.h"
#include "scene/backend_names.h"
#include "scene/scene.h"

namespace glc {

GLenum gl_primitive(Primitive p);

// The draw's vertices, state already sent:
// - immediate: glBegin, per vertex glColor4f, glNormal3f, glVertex4f, glEnd;
// - arrays: client arrays (glVertexPointer of 4 floats, glNormalPointer, glColorPointer of 4
//   floats, each array of its own), glDrawArrays;
// - vbo: the three attributes interleaved in one GL_ARRAY_BUFFER, the indices 0..n-1 in a
//   GL_ELEMENT_ARRAY_BUFFER, glDrawElements.
// A display list is made by the replay around the immediate path (gl_replay.cpp). Arrays and
// buffers are disabled, unbound and deleted again afterwards, so no draw leaves them to the next.
void send_vertices(const GlApi& gl, const Draw& draw, SubmitPath path);

}  // namespace glc
