# A soak of the three-axis box (ctest soak.three_axes: 20 s of run): every sample carries three
# axes through the relay's faults and a slave that is killed and restarted (it resumes every
# axis from its table). The verdict reads the tables' per-axis columns; tracking is the norm
# over the axes (docs/soak.md).
name: three-axes
deployment: ../../deployment/three-axis-box.yaml
duration_s: 20
set: ["dds.domain=57"]
seed: 7
progress_s: 10
rss_warmup_s: 10

constraints:
  deadline_misses: {max_percent: 2.0}       # as tests/soak/ci.yaml: a shared 2-core machine
  tracking: {rms_xm_minus_xs_m: 0.02, max_xm_minus_xs_m: 0.15}
  no_unscheduled_restarts: true

faults:
  - {at: 3, kind: loss, duration: 2, probability: 0.3}
  - {at: 7, kind: spike, duration: 2, factor: 3}
  - {at: 12, kind: kill, component: slave}
