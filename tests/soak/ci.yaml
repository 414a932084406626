# The soak the test suite runs (ctest soak.ci, about 70 s of run plus start and report): the
# soak deployment distributed on domain 200, every kind of fault once, the constraints a
# healthy run holds on a shared 2-core machine with headroom.
name: ci
deployment: ../../deployment/soak.yaml
duration_s: 60
set: ["dds.domain=200"]
seed: 7
progress_s: 10
rss_warmup_s: 15

constraints:
  deadline_misses: {max_per_topic: 400}
  input_age_p99_ms: 5
  delay_model_error_p99_ms: 20
  tracking: {rms_xm_minus_xs_m: 0.02, max_xm_minus_xs_m: 0.15}
  no_unscheduled_restarts: true
  rss_growth_mb: 20
  cpu_cores: 1.9

faults:
  - {at: 4, kind: loss, duration: 2, probability: 0.3}
  - {at: 7, kind: burst_loss, duration: 2, burst_s: 0.05, every_s: 0.5}
  - {at: 10, kind: duplicate, duration: 2, probability: 0.5}
  - {at: 13, kind: reorder, duration: 2, probability: 0.3, by_s: 0.004}
  - {at: 16, kind: spike, duration: 2, factor: 3}
  - {at: 20, kind: fast_fall, peak_s: 0.1, rate: 2}
  - {at: 24, kind: blackout, duration: 0.5}
  - {at: 27, kind: mute, component: master, duration: 0.5}
  - {at: 30, kind: kill, component: slave}
  - {at: 45, kind: kill, component: controller}
