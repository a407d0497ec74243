# Bad input: gluLookAt with up along the line of sight.
view:
  look_at:
    eye: [0, 5, 0]
    center: [0, 0, 0]
    up: [0, 1, 0]
draws:
  - mesh: {sphere: {}}
