# Bad input: an ortho projection without top.
projection: {ortho: {left: -1, right: 1, bottom: -1, near: -1, far: 1}}
draws:
  - mesh: {sphere: {}}
