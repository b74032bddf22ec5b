# error: followers: required: a list of at least one follower
name: corpus
