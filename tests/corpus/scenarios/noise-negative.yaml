# error: followers[0].noise_fraction: must be >= 0, got -0.01
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
    noise_fraction: -0.01
