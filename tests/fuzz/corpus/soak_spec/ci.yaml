# The soak the test suite runs (ctest soak.ci: 62 s of run, plus start-up and the report):
# the soak deployment distributed on domain 200, every kind of fault at least once, and
# constraints that a healthy run holds with headroom on a shared 2-core machine.
# Kills and mutes fall in the operator's free-motion phase (cycle time 0-19 s): in contact a
# device in safe mode lets the operator model push on into free space (docs/soak.md, "Limits").
name: ci
deployment: soak.yaml
duration_s: 62
set: ["dds.domain=200"]
seed: 7
progress_s: 10
rss_warmup_s: 15

constraints:
  deadline_misses: {max_percent: 2.0}   # 0.3 % on a quiet machine, 0.8 % under load 23
  input_age_p99_ms: 5
  delay_model_error_p99_ms: 20
  tracking: {rms_xm_minus_xs_m: 0.02, max_xm_minus_xs_m: 0.15}
  no_unscheduled_restarts: true
  rss_growth_mb: 20
  cpu_cores: 1.9

faults:
  - {at: 3, kind: loss, duration: 2, probability: 0.3}
  - {at: 5.5, kind: burst_loss, duration: 2, burst_s: 0.05, every_s: 0.5}
  - {at: 8, kind: duplicate, duration: 2, probability: 0.5}
  - {at: 10.5, kind: reorder, duration: 2, probability: 0.3, by_s: 0.004}
  - {at: 13, kind: spike, duration: 2, factor: 3}
  - {at: 16, kind: fast_fall, peak_s: 0.1, rate: 2}
  - {at: 18, kind: blackout, duration: 0.5}
  - {at: 42, kind: mute, component: master, duration: 0.5}
  - {at: 45, kind: kill, component: slave}
  - {at: 52, kind: kill, component: controller}
