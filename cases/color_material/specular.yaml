# Proves COLOR_MATERIAL mode SPECULAR (spec 2.14.3): c = (1, 0.6, 0.2) replaces s_cm, so the
# highlight is orange on a grey sphere: at the centre 0.04 + 0.2 + c = (255, 214, 112), grey
# (0.04 + 0.2 n . VP) away from the highlight.
description: Colour material in specular mode colours only the highlight.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -1.25, top: 1.25, near: -2, far: 2}
lights:
  - index: 0
material:
  diffuse: [0.2, 0.2, 0.2, 1]
  shininess: 16
enable: [lighting, depth_test, color_material]
color_material: {mode: specular}
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    color: [1, 0.6, 0.2, 1]
expect:
  known_deviations:
    - backend: glsl-phong-builtins
      reason: >-
        Light 0 keeps its default position (0, 0, 1, 0), for which Mesa's
        gl_LightSource[0].halfVector is (0, 0, 0, 0); a shader that reads the half vector from
        the built-in loses the highlight (195 LSB at most, 3,600 pixels over the threshold).
      evidence: >-
        GL 2.1 2.14.1 and GLSL 1.20 7.5; measured with Mesa 22.3.6 llvmpipe; with position
        (0, 0, 2, 0), the same direction, the comparison passes at 0 LSB, as glsl-phong does
        with the default; isolated in builtins/half_vector_default_light (docs/mesa-notes.md
        "Built-in uniforms").
  probes:
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere: the clear colour"}
    - at: [52, 62]
      rgba: [227, 160, 93, 255]
      why: >-
        n = (-0.225, -0.029, 0.974) = n.VP = n.h (h = (0, 0, 1)), n_z^16 = 0.656: 0.04 + 0.2*0.974
        + c*0.656 = (0.891, 0.629, 0.366) -> (227, 160, 93)
    - at: [108, 64]
      rgba: [35, 35, 35, 255]
      why: >-
        n = (0.869, 0.010, 0.494), n_z^16 ~ 1e-5: grey 0.04 + 0.2*0.494 = 0.139 -> 35 (34.9..35.4)
