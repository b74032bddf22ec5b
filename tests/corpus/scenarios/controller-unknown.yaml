# error: followers[0].controller: unknown value 'pid' (valid: nr, classic, perturbation, qls)
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
    controller: pid
