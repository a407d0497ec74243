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
