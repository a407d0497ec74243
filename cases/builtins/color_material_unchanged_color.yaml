# Two quads of one colour under COLOR_MATERIAL (mode diffuse): the spec's d_cm is the current
# colour c = (1, 0.6, 0.2) at both draws (2.14.3), so both are 0.2 * 0.2 + c * (n.VP = 1) =
# (1.04, 0.64, 0.24) -> (255, 163, 61). Fixed function and every shader that reads gl_Color
# agree; the built-in state probe shows that Mesa's gl_FrontMaterial.diffuse at the second draw
# is the glMaterial diffuse (0.8, 0.8, 0.8) instead of c (docs/mesa-notes.md "Built-in
# uniforms"), because the replay sends the materials with colour material off before each draw
# and the current colour does not change.
description: Colour material over two draws of one colour; the material built-ins at the second draw.
lights:
  - index: 0
enable: [lighting, color_material]
color_material: {mode: diffuse}
draws:
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [-0.5, 0, 0]
    color: [1, 0.6, 0.2, 1]
  - mesh: {grid: {n: 1, size: 0.8}}
    transform:
      - translate: [0.5, 0, 0]
    color: [1, 0.6, 0.2, 1]
expect:
  probes:
    - {region: [0, 0, 127, 35], rgba: [0, 0, 0, 0], why: "below both quads (y < 38.4): clear colour"}
    - region: [9, 41, 55, 87]
      rgba: [255, 163, 61, 255]
      why: "first quad: 0.2 * 0.2 + (1, 0.6, 0.2) * 1 = (1.04, 0.64, 0.24) -> (255, 163, 61)"
    - region: [73, 41, 119, 87]
      rgba: [255, 163, 61, 255]
      why: "second quad, the same colour: (1.04, 0.64, 0.24) -> (255, 163, 61)"
