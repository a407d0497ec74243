# Bad input: a user shader backend without its fragment shader.
draws:
  - mesh: {sphere: {}}
expect:
  compare:
    - {actual: "glsl:student.vert"}
