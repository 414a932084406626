# The plant of the paper's Section VI for long soaks: the operator repeats a 40 s cycle of
# free motion (two strokes) and contact with the wall (pushes of 2 N and 4 N, then a release),
# so an hour keeps exercising both. Round trip d(t) = 0.1 - 0.1 cos(pi t / 10) as in the paper,
# split tau1 = tau2 = d/2; the robust controller on measured stamps. Soak specs add the faults.
name: soak
period_s: 0.001
duration_s: 40
metrics_from_s: 1.0
steady_windows: [[25, 27], [30.5, 32]]

operator:
  arm: {mass: 0.35, damping: 5, stiffness: 5}
  repeat_s: 40                                       # the cycle below, again and again
  intent:
    - [0, -0.3]
    - [2, -0.3]
    - [5, -0.06]
    - [8, -0.3]
    - [11, -0.06]
    - [14, -0.3]
    - [16, -0.3]
    - [19, -0.03]
    - [21, 0.3]
    - [23, 2]
    - [27, 2]
    - [29, 4]
    - [32, 4]
    - [34, 1.5]
    - [36, 1.5]
    - [38, -0.3]                                     # release: back to free space
    - [40, -0.3]

master: {mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
slave: {mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
environment: {stiffness: 1000, damping: 10, mass: 0}

relay:
  round_trip: {cosine: {mean: 0.1, amplitude: 0.1, period: 20, phase: 0}}
  split: 0.5

controller:
  profile: robust
  delay_model: measured

dds:
  domain: 200
