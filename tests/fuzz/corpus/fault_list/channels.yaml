faults:
  - {at: 5, kind: blackout, duration: 1, channels: [measurements]}
  - {at: 10, kind: loss, duration: 2, probability: 0.5, channels: [command_to_slave, master_to_controller]}
  - {at: 20, kind: spike, duration: 3, factor: 3}
