# Bad input: the file is a list, not a mapping of keys.
- mesh: {sphere: {}}
