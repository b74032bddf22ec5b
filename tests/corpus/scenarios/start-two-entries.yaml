# error: followers[0].start: expected a list of 3 numbers
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b]
