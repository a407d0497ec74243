# Proves the perspective projection of gluPerspective (spec 2.11.1, 2.11.2): a lit cube 5 units
# away at fovy 45; its far edges are shorter than its near ones. Compare projection/ortho.
description: A lit cube in perspective; parallel edges converge.
projection:
  perspective: {fovy: 45, aspect: 1, near: 1, far: 10}
view:
  look_at: {eye: [0, 0, 5], center: [0, 0, 0], up: [0, 1, 0]}
lights:
  - index: 0
    position: [0.3, 0.5, 1, 0]
enable: [lighting, depth_test]
draws:
  - mesh: {cube: {size: 2}}
    transform:
      - rotate: {angle: 20, axis: [1, 0, 0]}
      - rotate: {angle: 30, axis: [0, 1, 0]}
expect:
  probes:
    - region: [55, 36, 97, 78]
      rgb: [154, 154, 154]
      why: "+z face, n = Rx(20)Ry(30)(0,0,1) = (0.5,-0.296,0.814), VP = (0.3,0.5,1)/1.158:
        0.04 + 0.8*(n.VP = 0.7047) = 0.6037 -> 154 over the whole face"
    - region: [29, 61, 41, 73]
      rgb: [32, 32, 32]
      why: "-x face, n = (-0.866,-0.171,0.470): 0.04 + 0.8*(n.VP = 0.1076) = 0.1261 -> 32"
    - region: [46, 90, 50, 94]
      rgb: [153, 153, 153]
      why: "+y face, n = (0, 0.940, 0.342): 0.04 + 0.8*(n.VP = 0.7013) = 0.6011 -> 153"
    - region: [0, 0, 127, 7]
      rgba: [0, 0, 0, 0]
      why: "the 8 vertices project to window y 10.4..100.6: rows 0..7 clear (0,0,0,0)"
    - region: [0, 104, 127, 127]
      rgba: [0, 0, 0, 0]
      why: "above the top vertex (window y 100.6): clear (0,0,0,0)"
