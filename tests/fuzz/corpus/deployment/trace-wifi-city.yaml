# The paper's plant and operator; the round trip replays a real trace: Wi-Fi + ISP in the
# same city (tyrell_roundtrip024, its first 41 s: median 120 ms, max 242 ms). Split tau1 = tau2 = d/2.
# Source, licence and slice: traces/NOTICE.md.
name: trace-wifi-city
period_s: 0.001
duration_s: 40
metrics_from_s: 1.0
steady_windows: [[24, 26], [29, 31], [35, 40]]

operator:
  arm: {mass: 0.35, damping: 5, stiffness: 5}        # Table I, unknown to the controller
  intent:                                            # f_h* knots [s, N], raised cosine between
    - [0, -0.3]
    - [1, -0.3]
    - [4, -0.06]
    - [7, -0.3]
    - [10, -0.06]
    - [13, -0.3]
    - [15, -0.3]
    - [19, -0.03]
    - [21, 0.3]
    - [23, 2]
    - [26, 2]
    - [28, 4]
    - [31, 4]
    - [33, 1.5]
    - [40, 1.5]

master: {mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
slave: {mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
environment: {stiffness: 1000, damping: 10, mass: 0}  # unknown to the controller

relay:
  round_trip: {trace: {file: traces/tyrell_roundtrip024_1-333.csv}}
  split: 0.5

controller:
  profile: robust           # Table I + delay schedule + sample clock (docs/design/robust-profile.md)
  delay_model: measured     # echoed stamps; the current round trip is held for the future
  tool: {mass: 1, damping: 1, stiffness: 1}
