# A soak on a real network: the relay replays the round-trip trace tyrell_roundtrip024 (Wi-Fi +
# 1 Gb + ISP in the same city; all of it, 122 s, looped: median 120 ms, max 242 ms, rising much
# faster than time now and then), split tau1 = tau2 = d/2, under the soak deployment's repeating
# operator cycle, for 5 minutes on domain 202, with a fault every 30 s. The trace and its
# licence: traces/NOTICE.md. Another trace (one RTT in ms per line) from the command line:
#   tether soak deployment/soak-traces.yaml \
#     --set 'set=["dds.domain=202", "relay.round_trip.trace.file=/path/to/trace.csv"]'
name: soak-traces
deployment: soak.yaml
duration_s: 300
set:
  - "dds.domain=202"
  - "relay={round_trip: {trace: {file: traces/tyrell_roundtrip024.csv, loop: true}}, split: 0.5}"
seed: 3
progress_s: 30
rss_warmup_s: 60

constraints:
  deadline_misses: {max_percent: 1.0}
  input_age_p99_ms: 5
  delay_model_error_p99_ms: 50
  tracking: {rms_xm_minus_xs_m: 0.02, max_xm_minus_xs_m: 0.5}
  no_unscheduled_restarts: true
  rss_growth_mb: 20
  cpu_cores: 1.9

# Kills and mutes in the operator's free-motion phase (cycle time 5 s of 40).
faults:
  - {at: 45, kind: loss, duration: 5, probability: 0.3}
  - {at: 85, kind: burst_loss, duration: 5, burst_s: 0.05, every_s: 0.5}
  - {at: 110, kind: reorder, duration: 5, probability: 0.3, by_s: 0.004}  # in contact
  - {at: 125, kind: kill, component: slave}
  - {at: 165, kind: spike, duration: 3, factor: 2}
  - {at: 190, kind: duplicate, duration: 5, probability: 0.5}            # in contact
  - {at: 205, kind: mute, component: master, duration: 0.5}
  - {at: 245, kind: blackout, duration: 0.5}
  - {at: 255, kind: fast_fall, peak_s: 0.15, rate: 2}
  - {at: 285, kind: kill, component: controller}
