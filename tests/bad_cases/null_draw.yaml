# Bad input: a draw that is null.
draws:
  - ~
