# error: q_diag: expected a list of 4 numbers
q_diag: [1, 2, 3]
r_diag: [1]
