# error: clock: unknown value 'sometimes' (valid: lockstep, wall)
clock: sometimes
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
