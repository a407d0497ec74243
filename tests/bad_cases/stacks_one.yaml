# Bad input: a sphere of one stack.
draws:
  - mesh: {sphere: {stacks: 1}}
