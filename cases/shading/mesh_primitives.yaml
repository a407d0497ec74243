# Proves the built-in meshes in their other primitive modes light as the spec says (2.6.1,
# 2.14.1): a torus as quad strips (its default) and as triangles, a sphere and a cube as
# triangles, and a grid as quads placed by a glMultMatrix transform step. Under the default
# light 0 the faces with normal (0, 0, 1) (the cube's front, the grid) are 0.04 + 0.8 = 0.84 ->
# 214 at every vertex; the torus's hole and the corners show the clear colour.
description: Torus, sphere, cube and grid meshes in their non-default primitive modes.
projection:
  ortho: {left: -2, right: 2, bottom: -2, top: 2, near: -2, far: 2}
lights:
  - index: 0
enable: [lighting, depth_test]
draws:
  - mesh: {torus: {major_radius: 0.6, minor_radius: 0.2, sides: 12, rings: 24}}
    transform: [{translate: [-1, 1, 0]}]
  - mesh: {torus: {major_radius: 0.6, minor_radius: 0.2, sides: 12, rings: 24,
                   primitive: triangles}}
    transform: [{translate: [1, 1, 0]}]
  - mesh: {sphere: {radius: 0.6, primitive: triangles}}
    transform: [{translate: [-1.2, -1, 0]}]
  - mesh: {cube: {size: 0.8, primitive: triangles}}
    transform: [{translate: [0, -1, 0]}]
  - mesh: {grid: {n: 4, size: 0.8, primitive: quads}}
    transform: [{matrix: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 1.2, -1, 0, 1]}]
expect:
  probes:
    - region: [53, 21, 74, 42]
      rgba: [214, 214, 214, 255]
      why: "the cube's front face (z = 0.4, normal (0, 0, 1)), two triangles: 0.04 + 0.8*1 =
        0.84 -> 214"
    - region: [91, 21, 112, 42]
      rgba: [214, 214, 214, 255]
      why: "the grid's 16 quads, moved to (1.2, -1) by the matrix: 0.04 + 0.8*1 = 0.84 -> 214"
    - region: [28, 92, 35, 99]
      rgba: [0, 0, 0, 0]
      why: "the quad-strip torus's hole (within 0.4 of its centre (-1, 1), window (32, 96)):
        clear"
    - region: [92, 92, 99, 99]
      rgba: [0, 0, 0, 0]
      why: "the triangle torus's hole around window (96, 96): clear"
    - region: [0, 0, 5, 5]
      rgba: [0, 0, 0, 0]
      why: "the corner: clear"
