# Command loss at speed: at 20 m/s the autonomy stack stops sending 0x076 and 0x077 for 3 s.
# After the 100 ms command timeout the ULC must report TMOUT and stop commanding; when the
# commands come back it takes over again. A controller that just goes silent leaves the modules
# to time out, an unintended disengage the watchdog faults on (spec 7.1); the driver presses OK
# a second after the stack is back to clear such an alert.
scenario:
  description: "Command loss for 3 s at 20 m/s"
  duration_s: 40
  commands:
    - {t_s: 0, lin_vel_mps: 0, yaw_rate_radps: 0, steer: true, pedals: true, shift: true, park: true}
    - {t_s: 1, lin_vel_mps: 20}
  configs:
    - {t_s: 0, lin_accel_mps2: 2.0, lin_decel_mps2: 2.0, lat_accel_mps2: 4.0, ang_accel_radps2: 1.0}
  events:
    - {t_s: 20, type: command_loss, duration_s: 3.0}
    - {t_s: 24, type: ok_button}
  checks:
    timeout_release_time_s: {max: 0.15}
