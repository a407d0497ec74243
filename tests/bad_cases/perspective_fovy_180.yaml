# Bad input: a field of view of 180 degrees (cot 90 = 0: no picture).
projection:
  perspective: {fovy: 180, near: 1, far: 100}
draws:
  - mesh: {sphere: {}}
