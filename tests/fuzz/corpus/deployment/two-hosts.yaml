# The paper's scenario (Section VI, Table I) across two hosts: the operator's side (operator,
# master, controller) on one, the remote site (relay, slave, environment) on the other, so
# commands and measurements cross the network between them.
#
# As written it runs on the testbed of network namespaces that `tools/netns-testbed.sh up 2`
# makes on one machine (docs/across-machines.md). For real machines put their addresses
# and interfaces here and drop `runner:` (the default is `ssh -o BatchMode=yes ADDRESS`).
# Variable round-trip delay d(t) = 0.1 - 0.1 cos(pi t / 10), split tau1 = tau2 = d/2.
# Contact with the wall (x = 0) at t = 20.10 s, when d is about 0.
name: two-hosts
period_s: 0.001
duration_s: 40
metrics_from_s: 1.0
steady_windows: [[24, 26], [29, 31], [35, 40]]

hosts:
  ops:
    address: 10.231.0.1
    interface: eth0
    runner: ip netns exec tether-h1
  lab:
    address: 10.231.0.2
    interface: eth0
    runner: ip netns exec tether-h2
discovery:
  mode: multicast           # or peers (initial peers from hosts:), or server

operator:
  host: ops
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

master: {host: ops, mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
slave: {host: lab, mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
environment: {host: lab, stiffness: 1000, damping: 10, mass: 0}  # unknown to the controller

relay:
  host: lab
  round_trip: {cosine: {mean: 0.1, amplitude: 0.1, period: 20, phase: 0}}
  split: 0.5

controller:
  host: ops
  profile: paper            # Table I exactly: every gain below, no schedule, period clock
  delay_model: known        # the paper's assumption: the profile above is known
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
