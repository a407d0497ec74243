# Bad input: a zero field of view.
projection: {perspective: {fovy: 0, near: 1, far: 10}}
draws:
  - mesh: {sphere: {}}
