# error-prefix: duration_s: 1e+09 s is 1e+12 ticks of dt_s 0.001 s; the run keeps every follower's track in memory, 
duration_s: 1e9
name: corpus
followers:
  - id: follower1
    start: [-3b, 2.4b, 0.6b]
