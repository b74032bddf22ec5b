# error: seed: expected a whole number >= 0, got '-1'
seed: -1
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
