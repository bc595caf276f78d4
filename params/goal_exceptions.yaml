# Comparisons of the issue-6 goal (ULC RMS error at most half the baseline's) that are out of
# reach without breaking a limit. `ulc_scenarios --goal` still checks the full goal and reports
# these as missed; the ctest `scenario_suite_goal` runs it with --goal-exceptions this file: a
# listed comparison passes while its ratio stays in (0.5, bound]. Above the bound it has
# regressed; at or below 0.5 it meets the goal and the entry must be removed. So the list can
# only shrink. docs/results.md gives the argument with the numbers.
goal_exceptions:
  - scenario: s_curve
    metric: speed_rms_ratio
    measured: 1.97
    bound: 2.05
    reason: "the ideal ramp steps to LIN_ACCEL 2.5 at once; a car held to LIN_ACCEL never makes up the jerk-limited onset's A^2/(2J) = 0.39 m/s over the 10 s ramp (RMS >= 0.16 m/s vs the 0.063 needed); the baseline reaches 0.126 only at up to 3.83 m/s^2"
  - scenario: preemption_naive_sender
    metric: speed_rms_ratio
    measured: 0.997
    bound: 1.01
    reason: "the naive sender's own COUNT trips the module's watchdog (FLTWDC, spec 7.1): from then on the module ignores both controllers and brakes the car to a stop at 925 N-m, the same for both"
  - scenario: preemption_naive_sender
    metric: yaw_rate_rms_ratio
    measured: 0.966
    bound: 0.98
    reason: "the same watchdog fault: the module ignores every steering command from either controller until OK"
