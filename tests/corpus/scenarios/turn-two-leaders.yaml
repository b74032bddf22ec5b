# error: leaders[0].path: a turn is allowed with one leader only
name: corpus
leaders:
  - id: a
    path: turn
  - id: b
    lateral: 20b
followers:
  - id: follower1
    follows: a
    start: [-3b, 2.4b, 0.6b]
