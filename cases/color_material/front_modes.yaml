# Proves each glColorMaterial mode on face FRONT alone (spec 2.14.3): five quads facing the
# default light 0 (n . VP = 1, h = (0, 0, 1), n . h = 1), each with one mode, take the current
# colour c as that material parameter and keep the defaults (a 0.2, d 0.8, s 0, e 0, shininess 0)
# for the others; the scene ambient is 0.2.
description: Colour material on face front in each of its five modes, one quad each.
lights:
  - index: 0
enable: [lighting, color_material]
draws:
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [-0.72, 0, 0]}]
    color_material: {face: front, mode: emission}
    color: [0.1, 0.05, 0, 1]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [-0.36, 0, 0]}]
    color_material: {face: front, mode: ambient}
    color: [1, 0.4, 0, 1]
  - mesh: {grid: {n: 1, size: 0.3}}
    color_material: {face: front, mode: diffuse}
    color: [0.6, 0.3, 0.9, 1]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [0.36, 0, 0]}]
    color_material: {face: front, mode: specular}
    color: [0.1, 0.05, 0.15, 1]
  - mesh: {grid: {n: 1, size: 0.3}}
    transform: [{translate: [0.72, 0, 0]}]
    color_material: {face: front, mode: ambient_and_diffuse}
    color: [0.5, 0.2, 0.7, 1]
expect:
  probes:
    - region: [10, 56, 25, 71]
      rgba: [240, 227, 214, 255]
      why: "e_cm = c: c + 0.2*0.2 + 0.8*1 = (0.94, 0.89, 0.84) -> (240, 227, 214)"
    - region: [33, 56, 48, 71]
      rgba: [255, 224, 204, 255]
      why: "a_cm = c: 0.2*c + 0.8*1 = (1.0, 0.88, 0.8) -> (255, 224, 204)"
    - region: [56, 56, 71, 71]
      rgba: [163, 87, 240, 255]
      why: "d_cm = c: 0.04 + c*1 = (0.64, 0.34, 0.94) -> (163, 87, 240)"
    - region: [79, 56, 94, 71]
      rgba: [240, 227, 252, 255]
      why: "s_cm = c, (n.h)^0 = 1 with s_cli = 1: 0.84 + c = (0.94, 0.89, 0.99) -> (240, 227, 252)"
    - region: [102, 56, 117, 71]
      rgba: [153, 61, 214, 255]
      why: "a_cm = d_cm = c: 0.2*c + c*1 = 1.2 c = (0.6, 0.24, 0.84) -> (153, 61, 214)"
    - region: [0, 0, 127, 40]
      rgba: [0, 0, 0, 0]
      why: "below the quads (window y < 54.4): the clear colour"
