# Bad input: a document that is a single number.
42
