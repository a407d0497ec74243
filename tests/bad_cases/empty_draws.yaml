# Bad input: draws is an empty list.
enable: [lighting]
draws: []
