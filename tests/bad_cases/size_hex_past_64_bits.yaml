# Bad input: a hexadecimal size past 64 bits (stoll used to throw out_of_range).
size: [0x1FFFFFFFFFFFFFFFFF, 16]
draws:
  - mesh: {sphere: {}}
