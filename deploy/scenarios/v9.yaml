# a V of nine: a leader and four followers on each side
# Each follower flies behind the one ahead of it (`follows`), starts 1.4 b out and 0.3 b up from
# it, and seeks its own drag minimum in the superposed wake of every aircraft ahead. Dither
# frequencies alternate 30 and 44 rad/s down each chain, so no follower dithers like the one it follows.
# A follower of a follower flies relative to that aircraft's pose low-passed over 1 s
# (`reference_tau_s`), so it does not copy its dither and seeking moves; without that most of
# them stall near their start (common/flight/src/follower.cpp).
name: v9
description: "a V of nine: a leader and four followers on each side"
clock: lockstep
dt_s: 0.001
duration_s: 20
seed: 1
leaders:
  - id: leader
    path: straight
followers:
  - id: left1
    follows: leader
    start: [-3b, 1.4b, 0.3b]
    controller: nr
  - id: left2
    follows: left1
    start: [-3b, 1.4b, 0.3b]
    reference_tau_s: 1
    controller: nr
    nr: {dither: {omega_y_rps: 44, omega_z_rps: 44}}
  - id: left3
    follows: left2
    start: [-3b, 1.4b, 0.3b]
    reference_tau_s: 1
    controller: nr
  - id: left4
    follows: left3
    start: [-3b, 1.4b, 0.3b]
    reference_tau_s: 1
    controller: nr
    nr: {dither: {omega_y_rps: 44, omega_z_rps: 44}}
  - id: right1
    follows: leader
    start: [-3b, -1.4b, 0.3b]
    controller: nr
  - id: right2
    follows: right1
    start: [-3b, -1.4b, 0.3b]
    reference_tau_s: 1
    controller: nr
    nr: {dither: {omega_y_rps: 44, omega_z_rps: 44}}
  - id: right3
    follows: right2
    start: [-3b, -1.4b, 0.3b]
    reference_tau_s: 1
    controller: nr
  - id: right4
    follows: right3
    start: [-3b, -1.4b, 0.3b]
    reference_tau_s: 1
    controller: nr
    nr: {dither: {omega_y_rps: 44, omega_z_rps: 44}}
