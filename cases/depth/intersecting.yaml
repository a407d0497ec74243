# Proves depth is interpolated per fragment (spec 3.5.1, 4.1.6): two quads turned 30 degrees about
# y in opposite directions cross at x = 0; left of it the red one is nearer, right of it the green
# one. The crossing lies on a pixel boundary, so no pixel centre is a tie.
description: Two intersecting quads; the depth test splits them along the crossing line.
projection:
  ortho: {left: -1, right: 1, bottom: -1, top: 1, near: -1, far: 1}
enable: [depth_test]
draws:
  - mesh: {grid: {n: 1, size: 1.6}}
    transform:
      - rotate: {angle: 30, axis: [0, 1, 0]}
    color: [1, 0, 0, 1]
  - mesh: {grid: {n: 1, size: 1.6}}
    transform:
      - rotate: {angle: -30, axis: [0, 1, 0]}
    color: [0, 1, 0, 1]
expect:
  probes:
    - region: [0, 0, 127, 10]
      rgba: [0, 0, 0, 0]
      why: >-
        below both quads (window y < 12.8): clear
    - region: [22, 15, 63, 112]
      rgba: [255, 0, 0, 255]
      why: >-
        X < 0: red's eye z = -X tan 30 > green's X tan 30, so red's z_w = (1 - z)/2 is less
    - region: [64, 15, 105, 112]
      rgba: [0, 255, 0, 255]
      why: >-
        X > 0: green's eye z = X tan 30 is the larger, so green's depth is less: green
