# Proves one-sided lighting (the default, spec 2.14.1) lights a back face with the front material
# and its own normal: two_side/back_material's scene without two_side. The right quad's normal
# points away from the light, n . VP = -1 clamps to 0, leaving ambient only: (10, 10, 10); the left
# quad is unchanged, (214, 10, 10). The back material is set but never used.
description: Without two-sided lighting a back face gets the front material, unlit (10).
lights:
  - index: 0
material:
  front: {diffuse: [0.8, 0, 0, 1]}
  back: {diffuse: [0, 0.8, 0, 1]}
enable: [lighting, depth_test]
draws:
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [-0.5, 0, 0]
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [0.5, 0, 0]
      - rotate: {angle: 180, axis: [0, 1, 0]}
expect:
  probes:
    - region: [10, 42, 54, 86]
      rgba: [214, 10, 10, 255]
      why: "left quad, front face, n = (0,0,1): front diffuse (0.8,0,0): (0.84, 0.04, 0.04) ->
        (214, 10, 10)"
    - region: [74, 42, 118, 86]
      rgba: [10, 10, 10, 255]
      why: "right quad's back, lit with the front material and its own normal (0,0,-1): n.VP =
        -1 -> 0, ambient 0.2*0.2 = 0.04 -> (10, 10, 10)"
    - {region: [60, 40, 67, 88], rgba: [0, 0, 0, 0], why: "between the quads (x -0.1..0.1): clear"}
    - {region: [0, 0, 127, 30], rgba: [0, 0, 0, 0], why: "below the quads (y < -0.4): clear"}
