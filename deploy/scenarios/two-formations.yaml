# Two formations on one domain: leaders A and B fly abreast, 12 b apart, each with a follower on
# each side. Each follower follows its own leader, but its cost is the superposed wake of every
# aircraft ahead of it, so the wakes of the other formation (11 to 13 b away) reach it too: weakly.
name: two-formations
description: two leaders 12 b apart with two followers each, on one domain
clock: lockstep
dt_s: 0.001
duration_s: 20
seed: 1
leaders:
  - id: leaderA
    path: straight
  - id: leaderB
    path: straight
    lateral: 12b
followers:
  - id: Aleft
    follows: leaderA
    start: [-3b, 1.4b, 0.3b]
    controller: nr
  - id: Aright
    follows: leaderA
    start: [-3b, -1.4b, 0.3b]
    controller: nr
  - id: Bleft
    follows: leaderB
    start: [-3b, 1.4b, 0.3b]
    controller: nr
  - id: Bright
    follows: leaderB
    start: [-3b, -1.4b, 0.3b]
    controller: nr
