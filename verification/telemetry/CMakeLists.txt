# verification/telemetry/: the host-side decoder of the firmware's telemetry frames
# (target/telemetry/FRAME.md). Filled by issue 5.
