# Proves the specular term f (n . h)^s_rm s_cm s_cli with shininess 8: the highlight sits where
# n is the half vector of the light and the (non-local) viewer (spec 2.14.1); the higher the
# exponent, the smaller the highlight. Compare basics/specular_1, _8, _32 and _128.
description: Blue sphere with a white highlight at shininess 8.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.5, 0.45, 1, 0]
material:
  diffuse: [0.2, 0.2, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 8
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
