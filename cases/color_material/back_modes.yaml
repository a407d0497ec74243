# Proves each glColorMaterial mode on face BACK alone under two-sided lighting (spec 2.14.3,
# 2.14.1): four quads turned 180 degrees about y show their back faces, whose normal, flipped,
# faces the default light 0 (n . VP = 1, n . h = 1). Each takes the current colour c as that
# parameter of the back material and keeps the defaults for the others (a 0.2, d 0.8, s 0, e 0,
# shininess 0); the scene ambient is 0.2. (Mode diffuse on face back is color_material/back_only.)
description: Colour material on face back in four modes, two-sided lighting, one back quad each.
light_model:
  two_side: true
lights:
  - index: 0
enable: [lighting, color_material]
draws:
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [-0.72, 0, 0]}, {rotate: {angle: 180, axis: [0, 1, 0]}}]
    color_material: {face: back, mode: emission}
    color: [0.1, 0.05, 0, 1]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [-0.36, 0, 0]}, {rotate: {angle: 180, axis: [0, 1, 0]}}]
    color_material: {face: back, mode: ambient}
    color: [1, 0.4, 0, 1]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [0.36, 0, 0]}, {rotate: {angle: 180, axis: [0, 1, 0]}}]
    color_material: {face: back, mode: specular}
    color: [0.1, 0.05, 0.15, 1]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [0.72, 0, 0]}, {rotate: {angle: 180, axis: [0, 1, 0]}}]
    color_material: {face: back, mode: ambient_and_diffuse}
    color: [0.5, 0.2, 0.7, 1]
expect:
  known_deviations:
    - backend: osmesa
      reason: >-
        The back-only colour material of color_material/back_only in three more modes: only
        emission is right; with ambient, specular and ambient_and_diffuse the back quads come out
        (255, 255, 255), (240, 255, 255) and (153, 255, 255) instead of the spec's (255, 224,
        204), (240, 227, 252) and (153, 61, 214): red right, green and blue wrong.
      evidence: >-
        spec 2.14.3 (ColorMaterial face BACK); measured with Mesa 22.3.6 llvmpipe through OSMesa
        over the probe regions (33, 56)-(48, 71), (79, 56)-(94, 71), (102, 56)-(117, 71);
        reference, glsl-gouraud, glsl-phong and glsl-phong-builtins give the spec's values;
        color_material/front_modes, the same scene on face front, matches the reference.
    - backend: egl
      reason: >-
        The same llvmpipe fixed-function path as osmesa: (255, 255, 255), (240, 255, 255) and
        (153, 255, 255) instead of (255, 224, 204), (240, 227, 252) and (153, 61, 214).
      evidence: >-
        spec 2.14.3; measured with Mesa 22.3.6 llvmpipe through EGL over the same probe
        regions.
    - backend: osmesa-softpipe
      reason: >-
        softpipe gets the back-only colour material wrong differently: (255, 235, 214), (240,
        224, 224) and (153, 31, 56) instead of (255, 224, 204), (240, 227, 252) and (153, 61,
        214); emission is right.
      evidence: >-
        spec 2.14.3; measured with Mesa 22.3.6 softpipe over the same probe regions.
  probes:
    - region: [10, 56, 25, 71]
      rgba: [240, 227, 214, 255]
      why: "back e_cm = c: c + 0.2*0.2 + 0.8*1 = (0.94, 0.89, 0.84) -> (240, 227, 214)"
    - region: [33, 56, 48, 71]
      rgba: [255, 224, 204, 255]
      why: "back a_cm = c: 0.2*c + 0.8*1 = (1.0, 0.88, 0.8) -> (255, 224, 204)"
    - region: [79, 56, 94, 71]
      rgba: [240, 227, 252, 255]
      why: "back s_cm = c, (n.h)^0 = 1 with s_cli = 1: 0.84 + c = (0.94, 0.89, 0.99) -> (240, 227,
        252)"
    - region: [102, 56, 117, 71]
      rgba: [153, 61, 214, 255]
      why: "back a_cm = d_cm = c: 1.2 c = (0.6, 0.24, 0.84) -> (153, 61, 214)"
    - region: [56, 0, 71, 127]
      rgba: [0, 0, 0, 0]
      why: "the column between the second and third quads (no quad at x = 0): the clear colour"
