# Bad input: a file of only a comment.
