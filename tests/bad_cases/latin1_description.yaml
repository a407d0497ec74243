description: "café au lait"
draws: [{mesh: {sphere: {}}}]
