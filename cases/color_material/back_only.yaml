# Proves COLOR_MATERIAL with face BACK changes only the back material (spec 2.14.3): with
# two-sided lighting the front-facing left quad keeps the default grey (214), the back-facing
# right quad takes c = (1, 0.6, 0.2) as its diffuse: (255, 163, 61).
description: Colour material on the back face only; the front face keeps its own material.
light_model:
  two_side: true
lights:
  - index: 0
enable: [lighting, depth_test, color_material]
color_material: {face: back, mode: diffuse}
draws:
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [-0.5, 0, 0]
    color: [1, 0.6, 0.2, 1]
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [0.5, 0, 0]
      - rotate: {angle: 180, axis: [0, 1, 0]}
    color: [1, 0.6, 0.2, 1]
expect:
  known_deviations:
    - backend: osmesa
      reason: >-
        Mesa's fixed function gets a back-only colour material wrong: the back quad comes out
        (255, 255, 255) instead of the spec's (255, 163, 61); with face front or front_and_back
        the same scene is right.
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 llvmpipe at window
        (96, 64): (255, 255, 255); reference and glsl-gouraud (255, 163, 61); the same scene
        with face front_and_back matches the reference on llvmpipe and softpipe.
    - backend: egl
      reason: >-
        The same llvmpipe fixed-function path as osmesa: the back-only colour material is not
        applied, the back quad is (255, 255, 255) instead of (255, 163, 61).
      evidence: spec 2.14.3; measured with Mesa 22.3.6 llvmpipe through EGL at window (96, 64).
    - backend: osmesa-softpipe
      reason: >-
        softpipe gets the back-only colour material wrong differently from llvmpipe: the back
        quad is (255, 20, 20) instead of (255, 163, 61).
      evidence: >-
        spec 2.14.3; measured with Mesa 22.3.6 softpipe at window (96, 64); face front_and_back
        matches the reference.
  probes:
    - region: [0, 0, 127, 35]
      rgba: [0, 0, 0, 0]
      why: >-
        below both quads (y < 38.4): clear colour
    - region: [9, 41, 55, 87]
      rgba: [214, 214, 214, 255]
      why: >-
        front face, default material: 0.2*0.2 + 0.8*1*(n.VP = 1) = 0.84 -> 214
    - region: [73, 41, 119, 87]
      rgba: [255, 163, 61, 255]
      why: >-
        back face, two-sided: n flipped to (0, 0, 1), n.VP = 1; back d_cm = c: 0.2*0.2 + c*1 =
        (1.04, 0.64, 0.24) -> (255, 163, 61)
