# Shows per-fragment (Phong) shading of shading/coarse_gouraud's scene: normals and eye positions
# interpolated, renormalized and lit per fragment give a smooth sphere and the full, round
# highlight in the middle of the cell where Gouraud misses it. GL fixed function never does
# this, so only Phong backends are compared.
description: The coarse sphere lit per fragment shows a smooth surface and a round highlight.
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
  compare:
    - {expected: reference-phong, actual: glsl-phong}
    - {expected: reference-phong, actual: glsl-phong-builtins}
    - {expected: reference-phong, actual: reference-phong-float}
  probes:
    - region: [73, 73, 79, 79]
      rgba: [255, 255, 255, 255]
      shading: fragment
      why: "around h = (0.25, 0.259, 0.933) (window 76.8, 77.2) the renormalized interpolated
        normal has n.h >= 0.9945, (n.h)^32 >= 0.839: 0.04 + 0.2*0.93 + 0.839 > 1 in every channel"
    - at: [72, 56]
      rgba: [60, 79, 171, 255]
      shading: fragment
      why: "weights (0.375, 0.293, 0.332) of eye normals (0,0,1), (0,-0.5,0.866), (0.5,0,0.866),
        renormalized (0.1761,-0.1554,0.9720): n.L = 0.7274, (n.h)^32 = 0.9107^32 = 0.0501:
        0.04 + (0.2,0.3,0.8)*0.7274 + 0.0501 = (0.2356, 0.3083, 0.6720) -> (60, 79, 171)"
    - at: [18, 50]
      rgba: [10, 10, 10, 255]
      why: "a cell whose vertex normals all have n.L <= 0, so any normalized blend of them does:
        ambient only, 0.2*0.2 = 0.04 -> 10"
    - {at: [20, 46], rgba: [10, 10, 10, 255], why: "the same unlit cell: 0.04 -> 10"}
    - region: [0, 0, 15, 15]
      rgba: [0, 0, 0, 0]
      why: "outside the unit sphere (radius 51.2 px): clear"
