# Bad input: glFrustum with near = 0, which GL rejects.
projection:
  frustum: {left: -1, right: 1, bottom: -1, top: 1, near: 0, far: 10}
draws:
  - mesh: {sphere: {}}
