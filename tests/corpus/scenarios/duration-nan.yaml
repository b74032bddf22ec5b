# error: duration_s: must be finite, got '.nan'
duration_s: .nan
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
