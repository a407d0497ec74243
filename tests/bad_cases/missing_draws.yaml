# Bad input: a case with no draws key.
size: [64, 64]
enable: [lighting]
