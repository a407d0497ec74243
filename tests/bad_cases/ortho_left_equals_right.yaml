# Bad input: glOrtho with left = right, which GL rejects.
projection:
  ortho: {left: 1, right: 1, bottom: -1, top: 1, near: -1, far: 1}
draws:
  - mesh: {sphere: {}}
