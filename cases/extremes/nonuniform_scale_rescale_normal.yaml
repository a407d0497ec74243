# Proves RESCALE_NORMAL is wrong by design under a non-uniform scale (spec 2.11.3: it assumes
# the modelview's upper 3x3 is a uniform scale times a rotation): the sphere is scaled by
# (1, 3, 1) into an ellipsoid, f is taken from the third row of the inverse (1, so nothing is
# rescaled), and the normals (M^-1)^T n = (n_x, n_y / 3, n_z) stay short where n_y dominates;
# diffuse there is a third of its NORMALIZE value. The reference models the spec's f, not the
# right normal.
description: RESCALE_NORMAL under a (1, 3, 1) scale leaves normals short, as the spec defines.
projection:
  ortho: {left: -1.25, right: 1.25, bottom: -3.25, top: 3.25, near: -4, far: 4}
size: [64, 160]
lights:
  - index: 0
    position: [0.3, 0.6, 0.74, 0]
enable: [lighting, depth_test, rescale_normal]
draws:
  - mesh: {sphere: {radius: 1, slices: 32, stacks: 16}}
    transform:
      - scale: [1, 3, 1]
