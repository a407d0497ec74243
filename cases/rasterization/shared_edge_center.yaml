# Isolates softpipe's handling of a pixel centre that lies exactly on an edge two triangles share.
# Spec 3.5.1: "if two polygons lie on either side of a common edge (with identical endpoints) on
# which a fragment center lies, then exactly one of the polygons results in the production of
# the fragment". The fan's two triangles share the edge from v0 (-0.46, 0.74) to v2 (0.46, -0.74),
# in window coordinates (17.28, 55.68) to (46.72, 8.32) on 64 x 64; the centre (20.5, 50.5) of
# pixel (20, 50) lies on it (edge function 0 in exact arithmetic). Unlit white: whichever triangle
# produces the fragment, the pixel is (255, 255, 255, 255). llvmpipe, which snaps to 1/256 of a
# pixel, draws it; softpipe, which rasterizes unsnapped float coordinates, draws neither
# triangle there and leaves the clear colour (measured).
description: A pixel centre on an edge two triangles share is drawn by exactly one of them.
size: [64, 64]
draws:
  - primitive: triangle_fan
    vertices:
      - {position: [-0.46, 0.74, 0]}
      - {position: [-1, 0, 0]}
      - {position: [0.46, -0.74, 0]}
      - {position: [1, 0.46, 0]}
expect:
  known_deviations:
    - backend: osmesa-softpipe
      reason: >-
        softpipe produces the fragment of pixel (20, 50), whose centre lies on the edge the fan's
        two triangles share, for neither of them: a crack of the clear colour (0, 0, 0, 0) where
        spec 3.5.1 requires exactly one triangle to produce it (255, 255, 255, 255).
      evidence: >-
        GL 2.1 3.5.1 (Polygon Rasterization, fragment centres on a common edge); measured on Mesa
        22.3.6 softpipe through glBegin/glEnd, client arrays and buffer objects: (0, 0, 0, 0) at
        (20, 50); llvmpipe (OSMesa), glsl-gouraud and the reference draw it white. Moving v0 by
        0.001 in x, off the centre, removes the crack. Found by glconform explore (seed 1, 4 scenes in
        3 minutes, one family on every softpipe submit path).
  probes:
    - at: [20, 50]
      rgba: [255, 255, 255, 255]
      why: "centre (20.5, 50.5) on the shared edge v0-v2: exactly one triangle produces it, white"
    - at: [30, 30]
      rgba: [255, 255, 255, 255]
      why: "inside the fan: white"
