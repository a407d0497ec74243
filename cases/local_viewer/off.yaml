# Proves the default infinite viewer (spec 2.14.1: VP_e = (0, 0, 1) when local_viewer is false):
# under a directional light from (0.2, 0, 1), h is the same at every vertex, n . h = 0.995, and
# the quad is one uniform sheen, (n . h)^64 = 0.73 everywhere. Compare local_viewer/on.
description: With an infinite viewer a flat quad under a directional light is uniformly shiny.
projection:
  perspective: {fovy: 45, aspect: 1, near: 1, far: 10}
view:
  look_at: {eye: [0, 0, 3], center: [0, 0, 0], up: [0, 1, 0]}
light_model:
  local_viewer: false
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
    - region: [16, 16, 111, 111]
      rgba: [222, 222, 255, 255]
      why: "h = (0.1961, 0, 1.9806)/1.9903 at every vertex, n.h = 0.99513, ^64 = 0.7318; n.VP =
        0.9806: 0.04 + 0.1*0.9806 + 0.7318 = 0.8699 -> 222, B 0.04 + 0.5*0.9806 + 0.7318 = 1.26 ->
        255"
