# error: recovery.max_age_s: must be shorter than hold_after_s
recovery:
  max_age_s: 0.5
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
