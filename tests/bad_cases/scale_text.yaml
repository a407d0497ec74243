# Bad input: a scale written as text.
draws:
  - transform: [{scale: big}]
    mesh: {sphere: {}}
