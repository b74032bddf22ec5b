# error: recovery.max_age_s: must be at most 256 ticks (dt_s x 256)
dt_s: 0.0001
recovery:
  max_age_s: 0.03
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
