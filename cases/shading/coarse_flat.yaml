# Proves flat shading of a lit mesh (spec 2.14.7): each triangle of a coarse 12x6 sphere (poles
# turned to +y and -y) takes the lit colour of its provoking vertex, so the facets show. Same
# scene as shading/coarse_gouraud and shading/coarse_phong.
description: A coarse lit sphere, flat shaded, shows its facets.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
    position: [0.4665, 0.483, 0.741, 0]
material:
  diffuse: [0.2, 0.3, 0.8, 1]
  specular: [1, 1, 1, 1]
  shininess: 32
shade_model: flat
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 12, stacks: 6}}
    transform:
      - rotate: {angle: -90, axis: [1, 0, 0]}
expect:
  probes:
    - region: [66, 79, 74, 87]
      rgba: [93, 119, 246, 255]
      shading: vertex
      why: "stack 2 triangle, provoking strip vertex 20 (theta 60, phi 300), eye n = (0.433, 0.5,
        0.75): n.L = 0.9993, (n.h)^32 = 0.9374^32 = 0.1265; 0.04 + d*0.9993 + 0.1265 with d =
        (0.2, 0.3, 0.8) = (0.3664, 0.4663, 0.9659) -> (93, 119, 246)"
    - region: [42, 51, 50, 61]
      rgba: [76, 95, 189, 255]
      shading: vertex
      why: "stack 3 triangle, provoking vertex 18 (theta 90, phi 270), eye n = (0, 0, 1): n.L =
        0.741, (n.h)^32 = 0.933^32 = 0.1087: (0.2969, 0.3710, 0.7415) -> (76, 95, 189)"
    - at: [18, 50]
      rgba: [10, 10, 10, 255]
      why: "a cell whose vertices all have n.L <= 0 (eye n (-1,0,0), (-0.866,-0.5,0), (-0.866,
        0,0.5), ...): ambient only, 0.2*0.2 = 0.04 -> 10, whichever vertex provokes"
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
