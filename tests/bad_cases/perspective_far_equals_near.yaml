# Bad input: far equal to near.
projection: {perspective: {fovy: 60, near: 5, far: 5}}
draws:
  - mesh: {sphere: {}}
