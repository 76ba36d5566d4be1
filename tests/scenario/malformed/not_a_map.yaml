# Malformed: a top level that is a list
- name: bad
- duration: 10
