# Bad input: 17 draws on an 8192 x 8192 framebuffer: past the pixels x draws limit.
size: [8192, 8192]
draws:
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
  - mesh: {cube: {}}
