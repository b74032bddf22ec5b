# error: dt_s: expected a number
dt_s: {a: 1}
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
