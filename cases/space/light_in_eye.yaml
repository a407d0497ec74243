# Proves a light specified with space: eye is taken as eye coordinates (identity modelview at
# glLightfv, spec 2.14.1): the same (1, 0, 0) as space/light_in_view now means the eye's +x, the
# right of the image, however the camera is placed, so the sphere is lit from the right.
description: A light given in eye space stays fixed to the camera; lit from the image's right.
projection:
  perspective: {fovy: 30, aspect: 1, near: 1, far: 10}
view:
  look_at: {eye: [5, 0, 0], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [1, 0, 0, 0]
    space: eye
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - region: [30, 54, 58, 74]
      rgba: [10, 10, 10, 255]
      why: "eye n = (-n_z, n_y, n_x) of the object normal, VP = (1,0,0): n.VP = -n_z <= 0 on the
        whole upper hemisphere, which is the image's left half (x < 64): 0.04 -> 10"
    - at: [100, 70]
      rgb: [143, 143, 143]
      shading: vertex
      why: "between the rings at n_z = -0.5556 (0.04 + 0.8*0.5556 = 0.4845) and -0.7071 (0.6057),
        weights 0.3723 and 0.2255 + 0.4022: 0.5606 -> 143"
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere (radius 48.7 px): clear"}
    - {region: [118, 118, 127, 127], rgba: [0, 0, 0, 0], why: "outside the sphere: clear"}
