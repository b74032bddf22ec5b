# error: wake.quadrature_nodes: must be 0 (default) or an even number in [2, 4096], got 3
wake:
  quadrature_nodes: 3
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
