# error: gamma: unknown key (a tuned file holds q_diag and r_diag only)
q_diag: [1e-9, 1e-9, 1e-13, 1e-13]
r_diag: [1e-17]
gamma: 1
