# Proves SINGLE_COLOR sums and clamps the specular term per vertex (spec 2.14.1, 2.14.6): the
# top vertex's 0.84 + 1 clamps to 1 before interpolation, the bottom vertices are 0.04, so the
# centroid is (1 + 0.08) / 3 = 0.36 (92), darker than separate_specular/separate_color's 163.
description: Single colour clamps diffuse plus specular per vertex; the centroid is 92.
light_model:
  color_control: single_color
lights:
  - index: 0
material:
  specular: [1, 1, 1, 1]
  shininess: 1
enable: [lighting]
draws:
  - primitive: triangles
    vertices:
      - {position: [0.9, -0.9, 0], normal: [1, 0, 0]}
      - {position: [0, 0.9, 0], normal: [0, 0, 1]}
      - {position: [-0.9, -0.9, 0], normal: [-1, 0, 0]}
expect:
  known_deviations:
    - backend: glsl-phong-builtins
      reason: >-
        Light 0 keeps its default position (0, 0, 1, 0), for which Mesa's
        gl_LightSource[0].halfVector is (0, 0, 0, 0); a shader that reads the half vector from
        the built-in loses the highlight (136 LSB at most, 6,614 pixels over the threshold).
      evidence: >-
        GL 2.1 2.14.1 and GLSL 1.20 7.5; measured with Mesa 22.3.6 llvmpipe; with position
        (0, 0, 2, 0), the same direction, the comparison passes at 0 LSB, as glsl-phong does
        with the default; isolated in builtins/half_vector_default_light (docs/mesa-notes.md
        "Built-in uniforms").
  probes:
    - region: [40, 44, 88, 44]
      rgba: [91, 91, 91, 255]
      shading: vertex
      why: "top vertex min(0.84 + 1, 1) = 1, bottom 0.04; weight l = (y + 0.9)/1.8 = 0.3307 at
        y_ndc = -0.3047: 0.04 + 0.96 l = 0.3575 -> 91 (the centroid, y 44.8, is 0.36 -> 92)"
    - region: [60, 20, 68, 20]
      rgba: [40, 40, 40, 255]
      shading: vertex
      why: "y_ndc = -0.6797, l = 0.1224: 0.04 + 0.96 l = 0.1575 -> 40"
    - region: [60, 100, 68, 100]
      rgba: [210, 210, 210, 255]
      shading: vertex
      why: "y_ndc = 0.5703, l = 0.8168: 0.04 + 0.96 l = 0.8241 -> 210 (separate_color: 255)"
    - region: [0, 100, 30, 127]
      rgba: [0, 0, 0, 0]
      why: "left of the edge x = -0.45 + y/2: clear"
    - {region: [0, 0, 127, 5], rgba: [0, 0, 0, 0], why: "below the base (window y 6.4): clear"}
    - region: [44, 44, 84, 44]
      rgba: [255, 255, 255, 255]
      shading: fragment
      why: "per fragment n = normalize(l1 - l3, 0, l2), here n_z >= 0.68: 0.04 + 0.8 n_z + 1*n_z
        >= 1.26, clamped -> 255"
