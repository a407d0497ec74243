# Bad input: gluLookAt with the eye at the centre.
view:
  look_at: {eye: [0, 0, 5], center: [0, 0, 5]}
draws:
  - mesh: {sphere: {}}
