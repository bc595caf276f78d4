# Comparisons of the goal (docs/results.md) that are out of reach without breaking a limit:
# `ulc_scenarios --goal --goal-exceptions FILE` judges a listed comparison against its entry
# (ratio in (0.5, bound]) instead of the 0.5 ratio, and fails once it meets the goal (remove the
# entry then), so the list can only shrink. Issue 9 left it empty: the ULC meets the goal on every
# scenario against the limit-matched baseline, and preemption_naive_sender is a fail-safe scenario
# judged by its own checks. Entries look like
#   - {scenario: NAME, metric: speed_rms_ratio, measured: R, bound: B, reason: "..."}
goal_exceptions: []
