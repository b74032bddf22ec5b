# error: (top level): expected a mapping
- name: corpus
- followers: []
