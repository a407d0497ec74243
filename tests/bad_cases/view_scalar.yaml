# Bad input: a word for the view.
view: identity
draws:
  - mesh: {sphere: {}}
