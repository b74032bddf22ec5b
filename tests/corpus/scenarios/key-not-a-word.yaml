# error: (line 6): a key must be a plain word
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
? {autopilot: ideal}
