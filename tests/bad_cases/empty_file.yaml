# Bad input: nothing but a comment.
