description: "bad \¿ byte"
draws: [{mesh: {sphere: {}}}]
