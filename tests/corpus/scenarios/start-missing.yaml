# error: followers[0].start: required: [x, y, z] in the followed aircraft's body frame, e.g. [-3b, 2.4b, 0.6b]
name: corpus
followers:
  - id: follower1
