# Bad input: a size past 64 bits, once an uncaught std::out_of_range.
size: [0x1FFFFFFFFFFFFFFFFF, 16]
draws: [{mesh: {sphere: {}}}]
