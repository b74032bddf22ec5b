# accepted (a fuzzing seed only): a tuned file as upwash-lab tune --out writes it
q_diag: [1e-09, 1e-09, 1e-13, 1e-13]
r_diag: [1e-17]
