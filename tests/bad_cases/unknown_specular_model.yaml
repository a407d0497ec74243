# Bad input: an unknown specular model.
specular_model: phong
draws:
  - mesh: {sphere: {}}
