# Bad input: a negative near plane.
projection: {perspective: {fovy: 60, near: -1, far: 10}}
draws:
  - mesh: {sphere: {}}
