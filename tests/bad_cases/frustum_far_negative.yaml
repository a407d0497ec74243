# Bad input: a frustum with a negative far plane.
projection: {frustum: {left: -1, right: 1, bottom: -1, top: 1, near: 1, far: -3}}
draws:
  - mesh: {sphere: {}}
