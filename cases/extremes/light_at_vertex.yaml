# Probes a positional light exactly at a vertex (spec 2.14.1): there VP is the zero vector and the
# spec leaves its normalization undefined, so the centre vertex's colour is whatever the
# implementation makes of 0/0; the case checks that it stays finite and local. The rim vertices'
# normals lean towards the centre (n . VP = 0.6), so the rim is 0.04 + 0.8 * 0.6 = 0.52 (133).
description: A positional light exactly at a fan's centre vertex; only that vertex is undefined.
lights:
  - index: 0
    position: [0, 0, 0, 1]
enable: [lighting]
draws:
  - primitive: triangle_fan
    vertices:
      - {position: [0, 0, 0], normal: [0, 0, 1]}
      - {position: [0.9, 0, 0], normal: [-0.6, 0, 0.8]}
      - {position: [0, 0.9, 0], normal: [0, -0.6, 0.8]}
      - {position: [-0.9, 0, 0], normal: [0.6, 0, 0.8]}
      - {position: [0, -0.9, 0], normal: [0, 0.6, 0.8]}
      - {position: [0.9, 0, 0], normal: [-0.6, 0, 0.8]}
