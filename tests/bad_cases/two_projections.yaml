# Bad input: perspective and ortho in one projection.
projection:
  perspective: {fovy: 45, aspect: 1, near: 1, far: 100}
  ortho: {left: -1, right: 1, bottom: -1, top: 1, near: -1, far: 1}
draws:
  - mesh: {sphere: {}}
