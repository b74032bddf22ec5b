# error: followers[1].start: starts 0.000 m from 'follower1', inside the minimum separation of 9.144 m
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
  - id: follower2
    start: [-3b, 2.4b, 0.6b]
