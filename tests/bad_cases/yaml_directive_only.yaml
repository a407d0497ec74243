# Bad input: a file of only a YAML directive.
%YAML 1.2
