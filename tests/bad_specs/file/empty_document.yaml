# an empty document: nothing but comments
# expect: empty_spec at 1:1: the spec is empty
# nothing else here: an empty spec is reported at its first line
