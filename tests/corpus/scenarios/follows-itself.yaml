# error: followers[0].follows: a follower cannot follow itself
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
    follows: follower1
