# Proves Gouraud shading is per-vertex lighting interpolated (spec 2.14.1, 3.5.1): on a coarse
# 12x6 sphere (vertices every 30 degrees) the diffuse shading shows Mach bands along the edges.
# The light is placed so that h points at the middle of a cell, 21 degrees from its four corners:
# (n . h)^32 is 0.11 at the nearest vertices, so Gouraud shows a tenth of the highlight. Compare
# shading/coarse_phong.
description: A coarse lit sphere, Gouraud shaded, with Mach bands and a missed highlight.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.4665, 0.483, 0.741, 0]
material:
  diffuse: [0.2, 0.3, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 12, stacks: 6}}
    transform:
      - rotate: {angle: -90, axis: [1, 0, 0]}
expect:
  probes:
    - at: [72, 56]
      rgba: [65, 82, 170, 255]
      shading: vertex
      why: "(72.5, 56.5) in the stack 3 triangle of eye normals (0,0,1), (0,-0.5,0.866), (0.5,0,
        0.866), lit (0.2969,0.3710,0.7415), (0.1200,0.1601,0.3602), (0.3237,0.4112,0.8487);
        weights (0.375, 0.293, 0.332): (0.2540, 0.3226, 0.6654) -> (65, 82, 170)"
    - at: [47, 56]
      rgba: [41, 52, 106, 255]
      shading: vertex
      why: "(47.5, 56.5) in the triangle of eye normals (-0.5,0,0.866), (-0.433,-0.5,0.75),
        (0,0,1), lit (0.1217,0.1625,0.3668), (0.0625,0.0737,0.1298), (0.2969,0.3710,0.7415);
        weights (0.3908, 0.2930, 0.3162): (0.1597, 0.2024, 0.4159) -> (41, 52, 106)"
    - at: [18, 50]
      rgba: [10, 10, 10, 255]
      why: "a cell whose vertices all have n.L <= 0 (eye n (-1,0,0), (-0.866,-0.5,0), (-0.866,
        0,0.5), ...): ambient only, 0.2*0.2 = 0.04 -> 10"
    - {at: [17, 58], rgba: [10, 10, 10, 255], why: "the same unlit cell: 0.04 -> 10"}
    - {at: [20, 46], rgba: [10, 10, 10, 255], why: "the same unlit cell: 0.04 -> 10"}
    - region: [0, 0, 15, 15]
      rgba: [0, 0, 0, 0]
      why: "outside the unit sphere (radius 51.2 px): clear"
    - {region: [112, 112, 127, 127], rgba: [0, 0, 0, 0], why: "outside the sphere: clear"}
    - region: [73, 73, 79, 79]
      rgba: [255, 255, 255, 255]
      shading: fragment
      why: "per fragment (shading/coarse_phong): around h the renormalized interpolated normal has
        (n.h)^32 >= 0.839: 0.04 + 0.2*0.93 + 0.839 > 1 in every channel -> white"
    - at: [72, 56]
      rgba: [60, 79, 171, 255]
      shading: fragment
      why: "per fragment: n = normalize(0.375 (0,0,1) + 0.293 (0,-0.5,0.866) + 0.332 (0.5,0,0.866))
        = (0.1761,-0.1554,0.9720), n.L = 0.7274, 0.9107^32 = 0.0501: (0.2356,0.3083,0.6720)"
