# Bad input: an unknown front_face.
front_face: clockwise
draws:
  - mesh: {sphere: {}}
