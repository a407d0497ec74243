# Bad input: a known deviation with no evidence.
draws:
  - mesh: {sphere: {}}
expect:
  known_deviations:
    - backend: osmesa-softpipe
      reason: fill rule differs
