# error: r_diag: has 3 entries; follower follower1 needs 1 or 10 (nr.differences)
q_diag: [1e-9, 1e-9, 1e-13, 1e-13]
r_diag: [1e-17, 1e-17, 1e-17]
