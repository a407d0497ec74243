# Bad input: a key holding an escape character (ESC, written \e in YAML) that would recolour a terminal.
"shin\e[31miness": 1
draws: [{mesh: {sphere: {}}}]
