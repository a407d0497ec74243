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
    - {expected: reference-phong, actual: reference-phong-float}
