# error: followers[0].nr.q_diag: entries must be > 0
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
    nr:
      q_diag: [0, 1e-9, 1e-13, 1e-13]
