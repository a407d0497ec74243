# Bad input: spot cutoff 179.
lights: [{index: 0, spot_cutoff: 179}]
draws:
  - mesh: {sphere: {}}
