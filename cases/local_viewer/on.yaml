# Proves LIGHT_MODEL_LOCAL_VIEWER (spec 2.14.1): with a local viewer, VP_e is the direction from
# each vertex to the eye at (0, 0, 0), so h varies across a flat quad and the highlight of a
# directional light becomes a spot where the eye sees the light's mirror image (x = 0.6 on the
# quad, eye 3 in front of it). Compare local_viewer/off.
description: With a local viewer a flat quad shows a specular spot, not a uniform sheen.
projection:
  perspective: {fovy: 45, aspect: 1, near: 1, far: 10}
view:
  look_at: {eye: [0, 0, 3], center: [0, 0, 0], up: [0, 1, 0]}
light_model:
  local_viewer: true
lights:
  - index: 0
    position: [0.2, 0, 1, 0]
material:
  diffuse: [0.1, 0.1, 0.5, 1]
  specular: [1, 1, 1, 1]
  shininess: 64
enable: [lighting]
draws:
  - mesh: {grid: {n: 32, size: 2}}
expect:
  probes:
    - region: [0, 0, 127, 9]
      rgba: [0, 0, 0, 0]
      why: "below the quad (its edge projects to y = 12.5): the clear colour (0,0,0,0)"
    - region: [90, 58, 99, 69]
      rgba: [255, 255, 255, 255]
      why: "the mirror spot near x = 0.6: n.h >= 0.9995 at every vertex, the least R at
        (0.75,0.125): 0.04 + 0.1*0.9806 + 0.9995^64 = 1.107 -> 255"
    - at: [29, 64]
      rgb: [98, 98, 198]
      why: "VP_e = -P/|P|, P = (x, y, -3); Gouraud 0.718 of (-0.688,0) n.h 0.9778, ^64 0.237,
        0.127 of (-0.625,0) and 0.155 of (-0.625,0.0625) n.h 0.9798, ^64 0.271, 0.270: R = 0.04 +
        0.1*0.9806 + 0.246 = 0.384, B = 0.04 + 0.5*0.9806 + 0.246 = 0.777 -> (98, 98, 198)"
