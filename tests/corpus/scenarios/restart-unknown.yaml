# error: recovery.restart: unknown value 'sometimes' (valid: never, on-failure)
recovery:
  restart: sometimes
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
