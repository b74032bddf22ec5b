# error: followers[0].start[1]: expected a length (metres, or spans as '2.4b'), got 'two'
name: corpus
followers:
  - id: follower1
    start: [-3b, two, 0.6b]
