# Proves what a modelview scale of 1e6 does without NORMALIZE or RESCALE_NORMAL (spec 2.11.3):
# the normals are (M^-1)^T n, 1e-6 long, so n . VP and n . h are a millionth of their unit value;
# diffuse and specular vanish and only a_cm a_cs = 0.04 (10) is left. Shininess 0 is not used, so
# (n . h)^s_rm is 0 too.
description: A sphere scaled by 1e6 without NORMALIZE is lit by the ambient term alone.
projection:
  ortho: {left: -1.25e+6, right: 1.25e+6, bottom: -1.25e+6, top: 1.25e+6,
          near: -2.0e+6, far: 2.0e+6}
lights:
  - index: 0
    position: [1, 1, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1.0e+6, 1.0e+6, 1.0e+6]
