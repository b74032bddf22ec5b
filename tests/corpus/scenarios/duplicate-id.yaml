# error: followers[1].id: duplicate id 'follower1'
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
  - id: follower1
    start: [-3b, -2.6b, 0.7b]
