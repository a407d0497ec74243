# Proves shininess 128, the largest legal value (spec 2.14.1, table 2.8): (n . h)^128 falls to
# half 6 degrees from h, so on a 32x16 sphere the highlight covers a vertex or two; per-vertex
# lighting shows it as a small blurred spot, or misses it where no vertex is near h.
description: Shininess 128 leaves a tiny highlight on a sphere.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.5, 0.45, 1, 0]
material:
  diffuse: [0.2, 0.2, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 128
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - region: [0, 0, 9, 9]
      rgba: [0, 0, 0, 0]
      why: "outside the sphere: the clear colour (0,0,0,0)"
    - region: [28, 32, 31, 34]
      rgba: [10, 10, 10, 255]
      why: "n.VP <= 0 at every vertex (f = 0): a_cm*a_cs = 0.2*0.2 = 0.04 -> 10"
    - at: [39, 90]
      rgb: [40, 40, 129]
      why: "(n.h)^128 < 1e-19 here; Gouraud 0.80 of (-0.5,0.5,0.707) n.VP = 0.5660, 0.20 of
        (-0.393,0.588,0.707) 0.6433: 0.04 + (0.2,0.2,0.8)*0.5814 = (0.156,0.156,0.505) -> (40, 40,
        129)"
    - at: [77, 77]
      rgb: [197, 197, 255]
      shading: vertex  # Gouraud interpolation decides the value; Phong shading differs
      why: "highlight: Gouraud 0.948 of (0.271,0.271,0.924): n.VP 0.9799, n.h 0.9952, ^128 =
        0.539; R = 0.04 + 0.2*0.9799 + 0.539 = 0.775; 0.052 of (0.138,0.138,0.981): 0.748; B
        > 1: (0.773, 0.773, 1) -> (197, 197, 255)"
