# A 6-axis haptic pair (a Phantom- or omega-class master with a 6-DOF slave) under the paper's
# delay d(t) = 0.1 - 0.1 cos(pi t / 10): the three-axis box's operator and walls on the first
# three axes, and three more axes that the operator sweeps in free motion inside their limits
# (the box's faces, as joint limits). All six travel in one sample per device and share the
# link's one round trip. Used for the 6-axis distributed timing (docs/results/multi-axis.md).
name: six-axis-box
period_s: 0.001
duration_s: 40
axes: 6
metrics_from_s: 1.0
steady_windows: [[37, 40]]                          # every axis 2 s after its last ramp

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
  intent_1:                                          # y: the same shape, later and softer
    - [0, -0.3]
    - [2, -0.3]
    - [6, -0.1]
    - [9, -0.3]
    - [16, -0.3]
    - [21, -0.03]
    - [23, 0.3]
    - [25, 1.5]
    - [28, 1.5]
    - [30, 3]
    - [33, 3]
    - [35, 1]
    - [40, 1]
  intent_2:                                          # z: into its face last
    - [0, -0.3]
    - [5, -0.3]
    - [18, -0.3]
    - [23, -0.03]
    - [25, 0.3]
    - [27, 2.5]
    - [33, 2.5]
    - [35, 1.5]
    - [40, 1.5]
  intent_3: [[0, -0.3], [8, -0.1], [16, -0.3], [24, -0.1], [32, -0.3], [40, -0.3]]
  intent_4: [[0, -0.3], [5, -0.5], [15, -0.2], [25, -0.5], [35, -0.2], [40, -0.2]]
  intent_5: [[0, -0.3], [10, -0.2], [20, -0.4], [30, -0.2], [40, -0.3]]

master: {mass: [1, 1.2, 1.1, 1, 1, 1], damping: 1, stiffness: 0, initial_position: -0.05}
slave: {mass: [1, 1.2, 1.1, 1, 1, 1], damping: 1, stiffness: 0, initial_position: -0.05}
environment:                                         # unknown to the controller
  stiffness: 1000
  damping: 10
  mass: 0
  box: {min: [-0.3, -0.3, -0.3, -0.3, -0.3, -0.3], max: [0, 0, 0, 0, 0, 0]}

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
