# Bad input: a tag that is a list.
tags: [spot, [nested]]
draws:
  - mesh: {sphere: {}}
