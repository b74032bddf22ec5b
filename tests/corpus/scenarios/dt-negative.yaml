# error: dt_s: must be > 0, got -0.001
dt_s: -0.001
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
