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
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - region: [49, 16, 60, 27]
      rgba: [10, 10, 10, 255]
      why: "light 0: n.VP = (z-1)/|VP| < 0 off the pole; light 1: n.VP <= 0 here: a_cm*a_cs = 0.04
        -> 10"
    - at: [94, 94]
      rgb: [132, 132, 132]
      why: "light 0 adds 0 off the pole (n.VP < 0); Gouraud 0.881 of (0.588,0.588,0.556) n.L =
        0.9997, 0.119 of (0.653,0.653,0.383) 0.9753: 0.04 + 0.8*0.6*0.9968 = 0.5184 -> 132"
