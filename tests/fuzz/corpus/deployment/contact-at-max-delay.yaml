# The paper's plant and operator with the delay phase shifted by pi: d(t) = 0.1 + 0.1 cos(pi t / 10),
# so contact (t = 20.10 s) happens at d = 0.2 s, the longest delay of the profile. Split tau1 = tau2 = d/2.
# Steady windows: the paper's, i.e. from 1 s after each force ramp ends to the next ramp
# (2 N, 4 N, 1.5 N holds); the contact transient is over by 24 s. d is 0.13-0.07 s, 0-0.005 s
# and 0.1-0.2 s in them.
name: contact-at-max-delay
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
  round_trip: {cosine: {mean: 0.1, amplitude: 0.1, period: 20, phase: 3.141592653589793}}
  split: 0.5

controller:
  profile: robust           # Table I + delay schedule + sample clock (docs/design/robust-profile.md)
  delay_model: measured     # echoed stamps; the current round trip is held for the future
  tool: {mass: 1, damping: 1, stiffness: 1}
