# Proves a view given as a matrix (glLoadMatrix, column-major, spec 2.11.2) is the modelview
# lights are specified under and draws are drawn under: the matrix is the look_at of
# space/light_in_view (rows (0, 0, -1, 0), (0, 1, 0, 0), (1, 0, 0, -5), (0, 0, 0, 1): the camera
# at +x looking at the origin), so the probes are that case's.
description: A view as a column-major matrix equals light_in_view's look_at.
projection:
  perspective: {fovy: 30, aspect: 1, near: 1, far: 10}
view:
  matrix: [0, 0, 1, 0, 0, 1, 0, 0, -1, 0, 0, 0, 0, 0, -5, 1]
lights:
  - index: 0
    position: [1, 0, 0, 0]
    space: view
enable: [lighting, depth_test]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
expect:
  probes:
    - region: [63, 63, 64, 64]
      rgb: [214, 214, 214]
      why: "VP = view * (1,0,0) = eye (0,0,1); the vertex object (1,0,0) faces it (0.84) at window
        (64, 64), its neighbours 11.25 deg away 0.04 + 0.8*0.9808 = 0.8246: weights 0.9141,
        0.0429, 0.0429 give 0.8386 -> 214 at the 4 pixels around it; per fragment the blended
        normal has n_z = 0.99993: 0.8399 -> 214"
    - at: [50, 70]
      rgb: [206, 206, 206]
      shading: vertex
      why: "weights (0.1773, 0.4151, 0.4076) on vertices of n.VP 0.9061, 0.9808, 0.9619: 0.04 +
        0.8*0.9599 = 0.8079 -> 206"
    - {region: [0, 0, 9, 9], rgba: [0, 0, 0, 0], why: "outside the sphere (radius 48.7 px): clear"}
    - {region: [118, 118, 127, 127], rgba: [0, 0, 0, 0], why: "outside the sphere: clear"}
