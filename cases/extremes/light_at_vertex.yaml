# Probes a positional light exactly at a vertex (spec 2.14.1): light 0 sits on the sphere's pole
# vertex (0, 0, 1), where VP is the zero vector and the spec leaves its normalization undefined.
# Every other vertex sees light 0 from inside the sphere (n . VP < 0), so it adds nothing there;
# light 1 gives the sphere its shape. Only the triangles around the pole are undefined; the case
# checks that the undefined value stays there and stays finite.
description: A positional light exactly at the sphere's pole vertex; only the pole is undefined.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0, 0, 1, 1]
  - index: 1
    diffuse: [0.6, 0.6, 0.6, 1]
    position: [1, 1, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
