# Bad input: a decimal comma.
lights: [{index: 0, spot_cutoff: '45,5'}]
draws:
  - mesh: {sphere: {}}
