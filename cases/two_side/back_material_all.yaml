# Proves every glMaterial parameter of the back face under two-sided lighting (spec 2.14.1,
# table 2.9), and ambient = diffuse set together on each face, the state glMaterial's
# GL_AMBIENT_AND_DIFFUSE leaves (2.14.2). The left quad faces light 0 (default, n . VP = 1,
# n . h = 1) with the front material; the right one, turned 180 degrees about y, shows its back
# face with the back material: emission, specular and shininess set too. Scene ambient 0.2.
# Light 0 is given the position (0, 0, 2, 0), the default direction: at the default position
# itself Mesa leaves gl_LightSource[0].halfVector at zero (docs/mesa-notes.md "Known
# deviations"), which would hide the back highlight from glsl-phong-builtins.
description: Two-sided lighting with every back material parameter set; front and back quads.
light_model:
  two_side: true
lights:
  - index: 0
    position: [0, 0, 2, 0]
material:
  front:
    ambient: [0.5, 0.5, 0.3, 1]
    diffuse: [0.5, 0.5, 0.3, 1]
  back:
    ambient: [0.25, 0.35, 0.2, 1]
    diffuse: [0.25, 0.35, 0.2, 1]
    specular: [0.5, 0.5, 0.5, 1]
    emission: [0.05, 0, 0, 1]
    shininess: 5
enable: [lighting]
draws:
  - mesh: {grid: {n: 1, size: 0.6}}
    transform: [{translate: [-0.5, 0, 0]}]
  - mesh: {grid: {n: 1, size: 0.6}}
    transform: [{translate: [0.5, 0, 0]}, {rotate: {angle: 180, axis: [0, 1, 0]}}]
expect:
  probes:
    - region: [14, 46, 49, 81]
      rgba: [153, 153, 92, 255]
      why: "front: a = d = (0.5, 0.5, 0.3): 0.2*a + d*1 = (0.6, 0.6, 0.36) -> (153, 153, 92)"
    - region: [78, 46, 113, 81]
      rgba: [217, 235, 189, 255]
      why: "back, normal flipped: e + 0.2*a + d*1 + s*1*(n.h = 1)^5 = (0.05 + 0.3 + 0.5, 0.42 +
        0.5, 0.24 + 0.5) = (0.85, 0.92, 0.74) -> (217, 235, 189)"
    - region: [0, 0, 127, 30]
      rgba: [0, 0, 0, 0]
      why: "below both quads (window y < 44.8): the clear colour"
