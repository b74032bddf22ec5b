# error: dt_s: expected a number, got 'fast'
dt_s: fast
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
