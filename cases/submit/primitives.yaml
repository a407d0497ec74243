# Proves that every way legacy GL submits geometry draws the same primitives (spec 2.8:
# DrawArrays and DrawElements are the Begin/End sequence they replace; 2.9: buffer objects only
# change where the arrays are read from; 5.4: CallList executes what was compiled): each of the
# six primitive types with its own colour and normal per vertex, lit by one directional light
# with colour material on the ambient and diffuse terms, rendered by client arrays, buffer
# objects and display lists, compared with the reference and, exactly, with immediate mode. The
# quads are flat-shaded: a smooth quad's diagonal is left to the implementation (spec 3.5.1) and
# differs between Mesa's submit paths (docs/mesa-notes.md "Rasterization conventions").
description: The six primitive types with per-vertex colours and normals, on every submit path.
size: [96, 64]
lights:
  - index: 0
    position: [1, 1, 2, 0]
material:
  specular: [0.5, 0.5, 0.5, 1]
  shininess: 16
enable: [lighting, normalize, color_material]
draws:
  - primitive: triangles
    vertices:
      - {position: [-0.93, -0.9, 0], normal: [-0.6, -0.4, 1], color: [0.2, 0.9, 0.3, 1]}
      - {position: [-0.37, -0.9, 0], normal: [0.6, -0.4, 1], color: [0.333, 0.783, 0.675, 1]}
      - {position: [-0.65, -0.1, 0], normal: [0, 0.4, 1], color: [0.467, 0.667, 0.425, 1]}
      - {position: [-0.93, -0.42, 0], normal: [-0.6, 0.08, 1], color: [0.6, 0.55, 0.8, 1]}
      - {position: [-0.594, -0.14, 0], normal: [0.12, 0.36, 1], color: [0.733, 0.433, 0.55, 1]}
      - {position: [-0.902, -0.1, 0], normal: [-0.54, 0.4, 1], color: [0.867, 0.317, 0.3, 1]}
  - primitive: triangle_strip
    vertices:
      - {position: [-0.28, -0.9, 0], normal: [-0.6, -0.4, 1], color: [0.2, 0.9, 0.3, 1]}
      - {position: [-0.28, -0.1, 0], normal: [-0.6, 0.4, 1], color: [0.333, 0.783, 0.675, 1]}
      - {position: [0, -0.82, 0], normal: [0, -0.32, 1], color: [0.467, 0.667, 0.425, 1]}
      - {position: [0, -0.18, 0], normal: [0, 0.32, 1], color: [0.6, 0.55, 0.8, 1]}
      - {position: [0.28, -0.9, 0], normal: [0.6, -0.4, 1], color: [0.733, 0.433, 0.55, 1]}
      - {position: [0.28, -0.1, 0], normal: [0.6, 0.4, 1], color: [0.867, 0.317, 0.3, 1]}
  - primitive: triangle_fan
    vertices:
      - {position: [0.65, -0.5, 0], normal: [0, 0, 1], color: [0.2, 0.9, 0.3, 1]}
      - {position: [0.93, -0.5, 0], normal: [0.6, 0, 1], color: [0.333, 0.783, 0.675, 1]}
      - {position: [0.79, -0.14, 0], normal: [0.3, 0.36, 1], color: [0.467, 0.667, 0.425, 1]}
      - {position: [0.51, -0.14, 0], normal: [-0.3, 0.36, 1], color: [0.6, 0.55, 0.8, 1]}
      - {position: [0.37, -0.5, 0], normal: [-0.6, 0, 1], color: [0.733, 0.433, 0.55, 1]}
      - {position: [0.51, -0.86, 0], normal: [-0.3, -0.36, 1], color: [0.867, 0.317, 0.3, 1]}
  - primitive: quads
    shade_model: flat
    vertices:
      - {position: [-0.93, 0.1, 0], normal: [-0.6, -0.4, 1], color: [0.2, 0.9, 0.3, 1]}
      - {position: [-0.65, 0.1, 0], normal: [0, -0.4, 1], color: [0.3, 0.812, 0.675, 1]}
      - {position: [-0.65, 0.9, 0], normal: [0, 0.4, 1], color: [0.4, 0.725, 0.425, 1]}
      - {position: [-0.93, 0.9, 0], normal: [-0.6, 0.4, 1], color: [0.5, 0.638, 0.8, 1]}
      - {position: [-0.622, 0.1, 0], normal: [0.06, -0.4, 1], color: [0.6, 0.55, 0.55, 1]}
      - {position: [-0.37, 0.26, 0], normal: [0.6, -0.24, 1], color: [0.7, 0.463, 0.3, 1]}
      - {position: [-0.37, 0.74, 0], normal: [0.6, 0.24, 1], color: [0.8, 0.375, 0.675, 1]}
      - {position: [-0.622, 0.9, 0], normal: [0.06, 0.4, 1], color: [0.9, 0.288, 0.425, 1]}
  - primitive: quad_strip
    vertices:
      - {position: [-0.28, 0.1, 0], normal: [-0.6, -0.4, 1], color: [0.2, 0.9, 0.3, 1]}
      - {position: [-0.28, 0.9, 0], normal: [-0.6, 0.4, 1], color: [0.333, 0.783, 0.675, 1]}
      - {position: [0, 0.18, 0], normal: [0, -0.32, 1], color: [0.467, 0.667, 0.425, 1]}
      - {position: [0, 0.82, 0], normal: [0, 0.32, 1], color: [0.6, 0.55, 0.8, 1]}
      - {position: [0.28, 0.1, 0], normal: [0.6, -0.4, 1], color: [0.733, 0.433, 0.55, 1]}
      - {position: [0.28, 0.9, 0], normal: [0.6, 0.4, 1], color: [0.867, 0.317, 0.3, 1]}
  - primitive: polygon
    vertices:
      - {position: [0.93, 0.5, 0], normal: [0.6, 0, 1], color: [0.2, 0.9, 0.3, 1]}
      - {position: [0.79, 0.848, 0], normal: [0.3, 0.35, 1], color: [0.333, 0.783, 0.675, 1]}
      - {position: [0.51, 0.848, 0], normal: [-0.3, 0.35, 1], color: [0.467, 0.667, 0.425, 1]}
      - {position: [0.37, 0.5, 0], normal: [-0.6, 0, 1], color: [0.6, 0.55, 0.8, 1]}
      - {position: [0.51, 0.152, 0], normal: [-0.3, -0.35, 1], color: [0.733, 0.433, 0.55, 1]}
      - {position: [0.79, 0.152, 0], normal: [0.3, -0.35, 1], color: [0.867, 0.317, 0.3, 1]}
expect:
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
    - {expected: osmesa, actual: osmesa@arrays, threshold: 0, edge: 0}
    - {expected: osmesa, actual: osmesa@vbo, threshold: 0, edge: 0}
    - {expected: osmesa, actual: osmesa@display_list, threshold: 0, edge: 0}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@arrays, threshold: 0, edge: 0}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@vbo, threshold: 0, edge: 0}
    - {expected: osmesa-softpipe, actual: osmesa-softpipe@display_list, threshold: 0, edge: 0}
    - {expected: egl, actual: egl@arrays, threshold: 0, edge: 0}
    - {expected: egl, actual: egl@vbo, threshold: 0, edge: 0}
    - {expected: egl, actual: egl@display_list, threshold: 0, edge: 0}
    # The flat quads lit per fragment: split along v1-v3 as under fixed function (spec 3.5.1
    # leaves the split open; llvmpipe's follows the shade model, not the shading).
    - {expected: reference-phong, actual: glsl-phong}
  probes:
    - region: [0, 30, 95, 33]
      rgba: [0, 0, 0, 0]
      why: "between the rows (y in -0.06..0.06; the shapes end at -0.1 and begin at 0.1): clear"
    - at: [32, 16]
      rgba: [0, 0, 0, 0]
      why: "(-0.323, -0.484), between the triangles (x <= -0.37) and the strip (x >= -0.28): clear"
    - at: [10, 48]
      rgb: [102, 131, 163]
      shading: vertex  # lit once at v3; per-fragment lighting interpolates the normal
      why: >-
        (-0.781, 0.516) in the first flat quad, coloured by its provoking vertex v3 (spec 2.14.7): c
        = (0.5, 0.638, 0.8), n = (-0.6, 0.4, 1)/1.233, VP = (1, 1, 2)/2.449, n.VP = 0.596, n.h =
        0.738; a_cm = d_cm = c: 0.2c + 0.596c + 0.5 * 0.738^16 = 0.796c + 0.0039 = (0.402, 0.512,
        0.641) -> (102.5, 130.5, 163.4)
