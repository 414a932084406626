# The paper's operator, devices and wall with the PD baseline of examples/pd_controller in
# place of the adaptive controller, and a CSV logger of the slave's position beside it:
# the whole graph as data (components: and connections:), nothing in shorthand.
#   tether sim examples/pd-baseline.yaml --set components.log.path=/tmp/x_s.csv
#   tether graph examples/pd-baseline.yaml --png /tmp/pd.png
# One-way delays of 5 ms, a LAN's: PD position-forward without delay compensation holds
# the stiff wall there. At the paper's delays (up to 0.1 s each way) it does not: try
# --set 'connections[2].delay={constant: 0.1}' and watch it diverge.
name: pd-baseline
period_s: 0.001
duration_s: 40
metrics_from_s: 1.0
steady_windows: [[24, 26], [29, 31], [35, 40]]

components:
  operator:
    kind: operator/intent
    arm: {mass: 0.35, damping: 5, stiffness: 5}
    intent: [[0, -0.3], [1, -0.3], [4, -0.06], [7, -0.3], [10, -0.06], [13, -0.3], [15, -0.3],
             [19, -0.03], [21, 0.3], [23, 2], [26, 2], [28, 4], [31, 4], [33, 1.5], [40, 1.5]]
  master: {kind: device/master, mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
  slave: {kind: device/slave, mass: 1, damping: 1, stiffness: 0, initial_position: -0.05}
  environment: {kind: environment/wall, stiffness: 1000, damping: 10, mass: 0}
  relay: {kind: relay/delay-shaping}
  pd: {kind: controller/pd, kp: 200, kd: 20, force_scale: 1}
  log: {kind: logger/csv, path: x_s.csv, field: x}   # relative: to the working directory

connections:
  - {from: operator.force, to: master.operator}
  - {from: environment.law, to: slave.environment}
  - {from: pd.command, to: slave.command, via: relay, delay: {constant: 0.005}}
  - {from: pd.command, to: master.command, via: relay, delay: {constant: 0.005}}
  - {from: slave.state, to: pd.slave, via: relay, delay: {constant: 0.005}}
  - {from: master.state, to: pd.master, via: relay, delay: {constant: 0.005}}
  - {from: slave.state, to: log.in}

recording:
  columns:
    x_m: master.x
    x_s: slave.x
    f_e: slave.force
    f_h: master.force
    f_cs: pd.f_cs
    f_cm: pd.f_cm
