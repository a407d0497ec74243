# Bad input: a per-draw light override with a bad cutoff.
lights: [{index: 0}]
draws:
  - mesh: {sphere: {}}
    lights:
      - {index: 1, position: [0, 0, 1, 1], spot_cutoff: 91}
