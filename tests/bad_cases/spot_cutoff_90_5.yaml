# Bad input: spot cutoff 90.5: neither in [0, 90] nor 180.
lights: [{index: 0, spot_cutoff: 90.5}]
draws:
  - mesh: {sphere: {}}
