# Bad input: ortho near equal to far.
projection: {ortho: {left: -1, right: 1, bottom: -1, top: 1, near: 2, far: 2}}
draws:
  - mesh: {sphere: {}}
