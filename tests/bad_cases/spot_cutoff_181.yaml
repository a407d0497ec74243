# Bad input: spot cutoff 181.
lights: [{index: 0, spot_cutoff: 181}]
draws:
  - mesh: {sphere: {}}
