// What GL is given: the harness passes every value of a Scene to GL through a float entry point
// (glVertex4f, glNormal3f, glColor4f, glLoadMatrixf, glLightfv, glMaterialfv, glLightModelfv,
// glClearColor), so GL computes from the values rounded to float (to nearest, as a C++ double to
// float conversion rounds). The loader rounds the Scene the same way, so the reference's picture
// is the one the spec defines for the input GL actually receives. The depth range and clear depth
// go through glDepthRange and glClearDepth, which take doubles, and stay as they are.
#pragma once

#include "scene/scene.h"

namespace glc {

void round_to_gl_floats(Scene& scene);

}  // namespace glc
