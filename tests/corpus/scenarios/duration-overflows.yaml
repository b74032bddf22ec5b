# error: duration_s: expected a number, got '1e309'
duration_s: 1e309
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
