# Bad input: an unknown projection form.
projection: {fisheye: {}}
draws:
  - mesh: {sphere: {}}
