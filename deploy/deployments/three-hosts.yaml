# The 3-UAV paper scenario (deploy/scenarios/paper-3uav.yaml) on three hosts: host a flies the
# leader and keeps the clock and the recorder; hosts b and c each fly one follower with its ESC
# and the wake-field shard that serves it (follower1 is shard 0's, follower2 shard 1's).
# Every host runs the same command with its own name (docs/PROTOCOL.md, "Several hosts"):
#   upwash-launch --scenario paper-3uav.yaml --deployment three-hosts.yaml --host a --out run
# The addresses are the test range of tests/integration/hosts.sh (10.231.0.0/24); put your
# vehicles' addresses here. Domain and run id are the run's, the same on every host: draw a new
# run id (12 hex digits) for each run.
domain: 40
run_id: 3a0b5e1f7c22
shards: 2
hosts:
  - name: a
    address: 10.231.0.1
    processes: [recorder, clock, uav/leader]
  - name: b
    address: 10.231.0.2
    processes: [uav/follower1, esc/follower1, wake/0]
  - name: c
    address: 10.231.0.3
    processes: [uav/follower2, esc/follower2, wake/1]
