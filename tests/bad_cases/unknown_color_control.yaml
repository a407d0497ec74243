# Bad input: an unknown colour control.
light_model: {color_control: separate}
draws:
  - mesh: {sphere: {}}
