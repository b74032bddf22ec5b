# error: followers[0].start: x must be behind the aircraft it follows (< 0)
name: corpus
followers:
  - id: follower1
    start: [3b, 2.4b, 0.6b]
