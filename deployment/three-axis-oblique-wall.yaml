# A 3-axis haptic pair against one oblique wall, under the paper's delay d(t) = 0.1 - 0.1
# cos(pi t / 10), split tau1 = tau2 = d/2: the half-space n . x > 0 with n along [1, 1, 0], so
# contact couples x and y (the wall pushes along n, in proportion to x + y). The operator pushes
# on x with the paper's knots and on y with half of them; z moves freely. Each axis' controller
# core models its axis alone against a wall of its own: with this wall that model is wrong, and
# docs/design/multi-axis.md reports what it does (bounded, with what force error).
name: three-axis-oblique-wall
period_s: 0.001
duration_s: 40
axes: 3
metrics_from_s: 1.0
steady_windows: [[24, 26], [29, 31], [35, 40]]

operator:
  arm: {mass: 0.35, damping: 5, stiffness: 5}        # every axis; unknown to the controller
  intent:                                            # x: the paper's knots [s, N]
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
  intent_1:                                          # y: half the paper's push
    - [0, -0.15]
    - [1, -0.15]
    - [4, -0.03]
    - [7, -0.15]
    - [10, -0.03]
    - [13, -0.15]
    - [15, -0.15]
    - [19, -0.015]
    - [21, 0.15]
    - [23, 1]
    - [26, 1]
    - [28, 2]
    - [31, 2]
    - [33, 0.75]
    - [40, 0.75]
  intent_2:                                          # z: free motion, a steady light pull
    - [0, -0.1]
    - [40, -0.1]

master: {mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
slave: {mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
environment:                                         # unknown to the controller
  stiffness: 1000
  damping: 10
  mass: 0
  wall: {normal: [1, 1, 0], offset: 0}              # scaled to unit length

relay:
  round_trip: {cosine: {mean: 0.1, amplitude: 0.1, period: 20, phase: 0}}
  split: 0.5

controller:
  profile: paper            # Table I on every axis, as the paper's single axis
  delay_model: known
  stamps: subsample
  predictor: two_stack
  tool: {mass: 1, damping: 1, stiffness: 1}
  alpha_p: 1
  alpha_f: 1
  omega: [-50, -50]
  upsilon: [-50, -50, -50, -50, -50, -50]
  p: [10, 10, 10, 10, 10, 10]
  lambda: 10
  #            K1/M1  D1/M1  1/M1   fh*/M1  K2/M2   D2/M2  1/M2
  gamma:      [20,    20,    0.2,   60,     3.0e6,  2.0e4, 0.1]
  theta_min:  [0,     0.5,   0.3,   -20,    0,      0.5,   0.5]
  theta_max:  [30,    30,    1.0,   20,     3000,   50,    1.0]
  theta_init: [6.25,  2.5,   0.625, 0,      0,      1,     1]
