# Bad input: a negative spot cutoff.
lights:
  - {index: 0, position: [0, 0, 2, 1], spot_cutoff: -5}
draws:
  - mesh: {sphere: {}}
