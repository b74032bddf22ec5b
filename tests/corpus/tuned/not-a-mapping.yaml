# error: (top level): expected a mapping with q_diag and r_diag
- 1
- 2
