# One hour at 1 kHz on this machine (docs/soak.md): the soak deployment distributed on
# domain 201, a fault every three minutes: every relay fault kind, kill -9 of every component
# (each restarted), and a mute (publishing nothing, staying alive) of each component whose
# consumers guard their input. Kills and mutes fall in the operator's free-motion phase
# (cycle time 5 s of 40); two relay faults hit the 4 N push in contact (cycle time 30 s).
name: soak-1h
deployment: soak.yaml
duration_s: 3600
set:
  - "dds.domain=201"
  - "dds.discovery_timeout_s=30"  # each component first populates its tables for the hour
  # Safe mode on a 50 ms input age, not 6 ms: on this shared machine stalls of 10-100 ms come
  # every few seconds under load, and every safe episode costs the loop (docs/soak.md, "Limits").
  - "dds.max_input_age_s=0.05"
seed: 1
progress_s: 30
rss_warmup_s: 60

constraints:
  deadline_misses: {max_percent: 1.0}
  input_age_p99_ms: 5
  delay_model_error_p99_ms: 20
  tracking: {rms_xm_minus_xs_m: 0.02, max_xm_minus_xs_m: 0.5}
  no_unscheduled_restarts: true
  rss_growth_mb: 20
  cpu_cores: 1.9

faults:
  - {at: 205, kind: loss, duration: 5, probability: 0.3}
  - {at: 365, kind: kill, component: relay}
  - {at: 565, kind: burst_loss, duration: 5, burst_s: 0.05, every_s: 0.5}
  - {at: 725, kind: mute, component: controller, duration: 0.5}
  - {at: 925, kind: duplicate, duration: 5, probability: 0.5}
  - {at: 1030, kind: duplicate, duration: 5, probability: 0.3}
  - {at: 1085, kind: kill, component: master}
  - {at: 1285, kind: reorder, duration: 5, probability: 0.3, by_s: 0.004}
  - {at: 1445, kind: mute, component: slave, duration: 1}
  - {at: 1645, kind: spike, duration: 3, factor: 3}
  - {at: 1805, kind: kill, component: controller}
  - {at: 2005, kind: fast_fall, peak_s: 0.15, rate: 2}
  - {at: 2150, kind: reorder, duration: 5, probability: 0.2, by_s: 0.003}
  - {at: 2165, kind: mute, component: relay, duration: 0.5}
  - {at: 2365, kind: blackout, duration: 1}
  - {at: 2525, kind: kill, component: slave}
  - {at: 2725, kind: loss, duration: 30, probability: 0.1}
  - {at: 2885, kind: kill, component: operator}
  - {at: 3085, kind: mute, component: master, duration: 0.5}
  - {at: 3245, kind: kill, component: environment}
  - {at: 3445, kind: blackout, duration: 0.5, channels: [measurements]}
