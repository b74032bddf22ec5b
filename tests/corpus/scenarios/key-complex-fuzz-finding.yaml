# error: (line 11): a key must be a plain word
duration_s: 20
seed: 1
leader:
  id: leader
  path: straight
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
    controller: nr
?   autopilot: i“eal
