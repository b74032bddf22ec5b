# error: duration_s: 1e+300 s is more than 2^53 ticks of dt_s 0.001 s, beyond which tick times are not exact
duration_s: 1e300
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
