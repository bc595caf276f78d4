# The robustness sweep (docs/robustness.md): simulator truths that differ from the controller's
# model (params/pacifica.yaml vehicle:, 2242 kg, powertrain 0.25 s, brake 0.1 s assumed) the
# way real cars do. Each car changes fields of the sim: section of params/pacifica.yaml (same
# names and ranges, docs/simulator.md); everything it does not name stays as there. The seed
# is the simulator's sensor-noise seed. Every scenario is played on every car:
#   ./build/release/apps/ulc_scenarios --cars params/robustness/cars.yaml ...
robustness:
  cars:
    - name: nominal
      description: "params/pacifica.yaml as it is: 2300 kg, powertrain 0.30 s, brake 0.12 s"
    - name: empty
      description: "driver only: 1950 kg, 13 % lighter than the model"
      seed: 2
      sim: {longitudinal: {mass_kg: 1950.0}}
    - name: full
      description: "seven seats and luggage: 2875 kg (+25 %), more rolling resistance"
      seed: 3
      sim: {longitudinal: {mass_kg: 2875.0, rolling_resistance: 0.015}}
    - name: slow_actuators
      description: "worn actuators: powertrain 0.45 s, brake 0.18 s (1.5x), steering 0.06 s delay"
      seed: 4
      sim:
        longitudinal: {powertrain_lag_s: 0.45, brake_lag_s: 0.18}
        steering: {delay_s: 0.06}
    - name: fast_actuators
      description: "powertrain 0.20 s, brake 0.08 s: faster than the model assumes"
      seed: 5
      sim: {longitudinal: {powertrain_lag_s: 0.20, brake_lag_s: 0.08}}
    - name: draggy
      description: "roof box and soft tyres: CdA 1.25 m^2, rolling resistance 0.020"
      seed: 6
      sim: {longitudinal: {drag_area_m2: 1.25, rolling_resistance: 0.020}}
    - name: low_grip_tyres
      description: "winter tyres: cornering stiffness -30 % front and rear"
      seed: 7
      sim: {lateral: {cornering_stiffness_front_npr: 105000.0, cornering_stiffness_rear_npr: 126000.0}}
    - name: stiff_tyres
      description: "low-profile tyres: cornering stiffness +30 %, front-biased (less understeer)"
      seed: 8
      sim: {lateral: {cornering_stiffness_front_npr: 210000.0, cornering_stiffness_rear_npr: 220000.0}}
    - name: slow_steering
      description: "steering actuator delay 0.10 s and lag 0.12 s (2.5x and 2x)"
      seed: 9
      sim: {steering: {delay_s: 0.10, lag_s: 0.12}}
    - name: uphill_12
      description: "every scenario on a 12 % uphill grade (a scenario's own grade events still apply)"
      seed: 10
      sim: {longitudinal: {road_grade: 0.12}}
    - name: downhill_8
      description: "every scenario on an 8 % downhill grade"
      seed: 11
      sim: {longitudinal: {road_grade: -0.08}}
    - name: noisy_sensors
      description: "sensor noise x3: wheel speeds 0.06 rad/s, torques 9 N-m, angle 0.15 deg"
      seed: 12
      sim:
        noise: {wheel_speed_radps: 0.06, brake_torque_nm: 9.0, axle_torque_nm: 9.0, steering_angle_deg: 0.15, vehicle_speed_mps: 0.03}
    - name: full_slow_uphill
      description: "the worst together: 2875 kg, powertrain 0.40 s, brake 0.16 s, 6 % uphill"
      seed: 13
      sim: {longitudinal: {mass_kg: 2875.0, powertrain_lag_s: 0.40, brake_lag_s: 0.16, road_grade: 0.06}}
