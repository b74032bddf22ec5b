# error: followers[0].gain: unknown key
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
    gain: 2
