# error: followers[0].follows: unknown aircraft 'ghost'
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
    follows: ghost
