# error: duration_s: shorter than one tick
duration_s: 1e-6
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
