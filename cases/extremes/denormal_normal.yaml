# Probes normals of length 1e-39 (a float denormal, a normal double) without NORMALIZE (spec
# 2.11.3: the normal is used as given): n . VP is 1e-39, so the diffuse term is 0 to any
# precision and only the ambient 0.04 (10) shows; float must not turn the denormal into a NaN.
description: Denormal normals without NORMALIZE light nothing but the ambient term.
size: [64, 64]
lights:
  - index: 0
enable: [lighting]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.8, -0.8, 0], normal: [0, 0, 1.0e-39]}
      - {position: [0.8, -0.8, 0]}
      - {position: [0.8, 0.8, 0]}
      - {position: [-0.8, 0.8, 0]}
expect:
  known_deviations:
    - backend: glsl-phong
      reason: >-
        Float flushes the 1e-39 normal: the interpolated normal renormalized per fragment is (0, 0, 1) in double (214) and zero in single precision (ambient 10). Outside the precision spec 2.1.1 asks for (magnitudes down to 2^-32 only).
      evidence: >-
        spec 2.1.1, 2.11.3; measured with Mesa 22.3.6 llvmpipe at window (6, 6): 10 against 214.
    - backend: glsl-phong-builtins
      reason: >-
        Float flushes the 1e-39 normal: the interpolated normal renormalized per fragment is (0, 0, 1) in double (214) and zero in single precision (ambient 10). Outside the precision spec 2.1.1 asks for (magnitudes down to 2^-32 only).
      evidence: >-
        spec 2.1.1, 2.11.3; measured with Mesa 22.3.6 llvmpipe at window (6, 6): 10 against 214.
