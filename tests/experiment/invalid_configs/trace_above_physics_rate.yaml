# expect: :3:13: output.trace_hz: is above the physics rate (1000 Hz
output:
  trace_hz: 2000
