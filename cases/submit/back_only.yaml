# Proves COLOR_MATERIAL with face BACK on every submit path (spec 2.14.3), the scene of
# color_material/back_only: with two-sided lighting the front-facing left quad keeps the default
# grey (214), the back-facing right quad takes c = (1, 0.6, 0.2) as its diffuse: (255, 163, 61).
# Mesa's fixed function gets it wrong in immediate mode; this case records what the other paths
# give (docs/mesa-notes.md "Known deviations").
description: Colour material on the back face only, through arrays, buffers and display lists.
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
    - backend: osmesa@arrays
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 255, 255) instead of (255, 163, 61) when
        the colour comes per vertex through client arrays and glDrawArrays.
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 llvmpipe: (255, 255, 255)
        over the back quad, 194 LSB at most, 2,704 pixels over the threshold; the reference and the
        front quad (214) are right.
    - backend: osmesa@vbo
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 255, 255) instead of (255, 163, 61) when
        the colour comes per vertex through buffer objects and glDrawElements.
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 llvmpipe: (255, 255, 255)
        over the back quad, 194 LSB at most, 2,704 pixels over the threshold; the reference and the
        front quad (214) are right.
    - backend: osmesa@display_list
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 255, 255) instead of (255, 163, 61) when
        the colour comes per vertex through a display list (glNewList, glCallList).
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 llvmpipe: (255, 255, 255)
        over the back quad, 194 LSB at most, 2,704 pixels over the threshold; the reference and the
        front quad (214) are right.
    - backend: osmesa-softpipe@arrays
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 20, 20) instead of (255, 163, 61) when
        the colour comes per vertex through client arrays and glDrawArrays.
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 softpipe: (255, 20, 20)
        over the back quad, 143 LSB at most, 2,704 pixels over the threshold; the reference and the
        front quad (214) are right.
    - backend: osmesa-softpipe@vbo
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 20, 20) instead of (255, 163, 61) when
        the colour comes per vertex through buffer objects and glDrawElements.
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 softpipe: (255, 20, 20)
        over the back quad, 143 LSB at most, 2,704 pixels over the threshold; the reference and the
        front quad (214) are right.
    - backend: osmesa-softpipe@display_list
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 20, 20) instead of (255, 163, 61) when
        the colour comes per vertex through a display list (glNewList, glCallList).
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 softpipe: (255, 20, 20)
        over the back quad, 143 LSB at most, 2,704 pixels over the threshold; the reference and the
        front quad (214) are right.
    - backend: egl@arrays
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 255, 255) instead of (255, 163, 61) when
        the colour comes per vertex through client arrays and glDrawArrays.
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 llvmpipe through EGL: (255,
        255, 255) over the back quad, 194 LSB at most, 2,704 pixels over the threshold; the
        reference and the front quad (214) are right.
    - backend: egl@vbo
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 255, 255) instead of (255, 163, 61) when
        the colour comes per vertex through buffer objects and glDrawElements.
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 llvmpipe through EGL: (255,
        255, 255) over the back quad, 194 LSB at most, 2,704 pixels over the threshold; the
        reference and the front quad (214) are right.
    - backend: egl@display_list
      reason: >-
        The back-only colour material is applied wrongly on this path as in immediate mode
        (color_material/back_only): the back quad is (255, 255, 255) instead of (255, 163, 61) when
        the colour comes per vertex through a display list (glNewList, glCallList).
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 llvmpipe through EGL: (255,
        255, 255) over the back quad, 194 LSB at most, 2,704 pixels over the threshold; the
        reference and the front quad (214) are right.
  compare:
    - {expected: reference, actual: osmesa@arrays}
    - {expected: reference, actual: osmesa@vbo}
    - {expected: reference, actual: osmesa@display_list}
    - {expected: reference, actual: osmesa-softpipe@arrays}
    - {expected: reference, actual: osmesa-softpipe@vbo}
    - {expected: reference, actual: osmesa-softpipe@display_list}
    - {expected: reference, actual: egl@arrays}
    - {expected: reference, actual: egl@vbo}
    - {expected: reference, actual: egl@display_list}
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
