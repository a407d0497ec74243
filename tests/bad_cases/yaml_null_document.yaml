# Bad input: a document that is only null (~).
~
