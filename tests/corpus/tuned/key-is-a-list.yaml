# error: (top level): a key that is not a name
[a]: 1
q_diag: [1e-9, 1e-9, 1e-13, 1e-13]
