# Probes normals of length 1e-39 under NORMALIZE (spec 2.11.3: n / ||n||, well defined for any
# nonzero n): in double 1e-39 is a normal number and the normal becomes (0, 0, 1), lit to 0.84
# (214). In float it is a denormal; n . n = 1e-78 underflows to 0, the length is 0 and the
# normalization divides by zero (the reference takes the zero normal and flags it). The right
# quad's 1e-300 reaches GL as 0 (glNormal3f rounds it), a zero normal in both precisions,
# undefined under NORMALIZE. The case measures where each precision breaks down.
description: Under NORMALIZE double recovers a denormal normal of 1e-39, float does not.
size: [64, 64]
lights:
  - index: 0
enable: [lighting, normalize]
draws:
  - primitive: quads
    vertices:
      - {position: [-0.9, -0.4, 0], normal: [0, 0, 1.0e-39]}
      - {position: [-0.1, -0.4, 0]}
      - {position: [-0.1, 0.4, 0]}
      - {position: [-0.9, 0.4, 0]}
      - {position: [0.1, -0.4, 0], normal: [0, 0, 1.0e-300]}
      - {position: [0.9, -0.4, 0]}
      - {position: [0.9, 0.4, 0]}
      - {position: [0.1, 0.4, 0]}
expect:
  known_deviations:
    - backend: osmesa
      reason: >-
        NORMALIZE of a 1e-39 normal in single precision: n . n underflows to 0, the normal is lost and the left quad keeps the ambient 10, where double normalizes it to (0, 0, 1) (214). Outside the precision spec 2.1.1 asks for (magnitudes down to 2^-32 only).
      evidence: >-
        spec 2.1.1, 2.11.3; measured with Mesa 22.3.6 at window (3, 19): 10 against 214.
    - backend: egl
      reason: >-
        NORMALIZE of a 1e-39 normal in single precision: n . n underflows to 0, the normal is lost and the left quad keeps the ambient 10, where double normalizes it to (0, 0, 1) (214). Outside the precision spec 2.1.1 asks for (magnitudes down to 2^-32 only).
      evidence: >-
        spec 2.1.1, 2.11.3; measured with Mesa 22.3.6 at window (3, 19): 10 against 214.
    - backend: osmesa-softpipe
      reason: >-
        NORMALIZE of a 1e-39 normal in single precision: n . n underflows to 0, the normal is lost and the left quad keeps the ambient 10, where double normalizes it to (0, 0, 1) (214). Outside the precision spec 2.1.1 asks for (magnitudes down to 2^-32 only).
      evidence: >-
        spec 2.1.1, 2.11.3; measured with Mesa 22.3.6 at window (3, 19): 10 against 214.
    - backend: glsl-gouraud
      reason: >-
        NORMALIZE of a 1e-39 normal in single precision: n . n underflows to 0, the normal is lost and the left quad keeps the ambient 10, where double normalizes it to (0, 0, 1) (214). Outside the precision spec 2.1.1 asks for (magnitudes down to 2^-32 only).
      evidence: >-
        spec 2.1.1, 2.11.3; measured with Mesa 22.3.6 at window (3, 19): 10 against 214.
    - backend: glsl-phong
      reason: >-
        NORMALIZE of a 1e-39 normal in single precision: n . n underflows to 0, the normal is lost and the left quad keeps the ambient 10, where double normalizes it to (0, 0, 1) (214). Outside the precision spec 2.1.1 asks for (magnitudes down to 2^-32 only).
      evidence: >-
        spec 2.1.1, 2.11.3; measured with Mesa 22.3.6 at window (3, 19): 10 against 214.
    - backend: glsl-phong-builtins
      reason: >-
        NORMALIZE of a 1e-39 normal in single precision: n . n underflows to 0, the normal is lost and the left quad keeps the ambient 10, where double normalizes it to (0, 0, 1) (214). Outside the precision spec 2.1.1 asks for (magnitudes down to 2^-32 only).
      evidence: >-
        spec 2.1.1, 2.11.3; measured with Mesa 22.3.6 at window (3, 19): 10 against 214.
