# error: r_diag[0]: must be finite, got '.nan'
q_diag: [1e-9, 1e-9, 1e-13, 1e-13]
r_diag: [.nan]
