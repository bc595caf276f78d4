# The ctest subset of the robustness sweep (robustness_sweep_smoke): the lightest and the
# heaviest car of params/robustness/cars.yaml. The full sweep is docs/robustness.md's command.
robustness:
  cars:
    - name: empty
      description: "driver only: 1950 kg"
      seed: 2
      sim: {longitudinal: {mass_kg: 1950.0}}
    - name: full
      description: "2875 kg (+25 %), more rolling resistance"
      seed: 3
      sim: {longitudinal: {mass_kg: 2875.0, rolling_resistance: 0.015}}
