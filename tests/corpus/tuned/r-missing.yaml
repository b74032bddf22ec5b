# error: r_diag: missing
q_diag: [1e-9, 1e-9, 1e-13, 1e-13]
