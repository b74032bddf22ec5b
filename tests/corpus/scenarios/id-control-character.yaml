# error: followers[0].id: must be letters, digits, '_' or '-' only
name: corpus
followers:
  - id: "follower\u0001one"
    start: [-3b, 2.4b, 0.6b]
