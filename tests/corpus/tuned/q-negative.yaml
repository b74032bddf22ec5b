# error: q_diag[1]: must be > 0, got '-1e-9'
q_diag: [1e-9, -1e-9, 1e-13, 1e-13]
r_diag: [1e-17]
