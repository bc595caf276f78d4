#pragma once
// What only the simulator knows: the true plant behind the virtual Pacifica (ulc/sim).
//
// The controller reads params::VehicleParams (its model of the car); the simulator reads the
// same `vehicle:` section for geometry and limits and adds this `sim:` section with the truth
// the controller must not know exactly: true mass, drag, tyre stiffness, yaw inertia, actuator
// lags and delays, sensor noise, road grade, and the module configuration (override
// thresholds, watchdog braking). Loaded by load_sim() (load.hpp); every field is documented
// with its unit and default in docs/simulator.md.

#include <array>
#include <cstdint>
#include <string>

namespace ulc::params {

struct SimParams {
  /// Longitudinal plant: F = F_drive - F_brake - F_roll - F_drag - m g sin(atan(grade)).
  struct Longitudinal {
    double mass_kg = 2300.0;             ///< true mass (curb + load)
    double drag_area_m2 = 0.97;          ///< true Cd*A
    double air_density_kgpm3 = 1.225;    ///< rho in F_drag = rho/2 Cd A v|v|
    double rolling_resistance = 0.013;   ///< true C_rr in F_roll = C_rr m g cos(theta)
    double road_grade = 0.0;             ///< rise over run, + uphill ahead (0.1 = 10 %)
    double powertrain_lag_s = 0.30;      ///< first-order lag, axle torque demand -> actual
    double creep_torque_nm = 400.0;      ///< idle creep axle torque in D/L/R at standstill
    double creep_fade_speed_mps = 2.5;   ///< creep falls linearly to 0 at this speed
    double brake_lag_s = 0.12;           ///< first-order lag, brake torque demand -> actual
    double brake_nm_per_bar = 80.0;      ///< brake torque per bar of brake pressure
  };

  /// Lateral plant: kinematic bicycle below kinematic_below_mps, linear-tyre dynamic bicycle
  /// above dynamic_above_mps, blended linearly in between.
  struct Lateral {
    double yaw_inertia_kgm2 = 4800.0;               ///< I_z about the centre of mass
    double cornering_stiffness_front_npr = 150000.0;  ///< C_f, front axle, N/rad
    double cornering_stiffness_rear_npr = 180000.0;   ///< C_r, rear axle, N/rad
    double kinematic_below_mps = 3.0;               ///< pure kinematic model below this speed
    double dynamic_above_mps = 6.0;                 ///< pure dynamic model above this speed
  };

  /// Steering actuator: delay -> rate limit -> first-order lag -> physical stop.
  struct Steering {
    double delay_s = 0.04;                  ///< transport delay of the angle target
    double lag_s = 0.06;                    ///< first-order lag of the wheel behind its setpoint
    double manual_rate_degps_per_nm = 30.0;  ///< wheel rate per N-m of column torque, manual
  };

  /// DBW module configuration (spec sections 5 and 7; "configurable" there).
  struct Modules {
    double steer_override_torque_nm = 3.5;    ///< |driver torque| above this latches OVERRIDE
    double brake_override_pedal = 0.10;       ///< driver brake pedal fraction that overrides
    double throttle_override_pedal = 0.10;    ///< driver throttle pedal fraction that overrides
    double watchdog_brake_torque_nm = 925.0;  ///< fault-action braking (spec: 0.25 = 925 N-m)
    bool watchdog_fault_on_disengage = true;  ///< enabled->disabled raises FLTWDC (spec 7.1)
    double shift_duration_s = 0.5;            ///< time from accepted gear command to new gear
    double shift_max_speed_mps = 0.1;         ///< a shift needs |v| below this
    double shift_min_brake_torque_nm = 300.0;  ///< ... and at least this much brake torque
  };

  /// Sensor noise, one standard deviation of zero-mean Gaussian noise added before the codec
  /// quantises each field to its resolution.
  struct SensorNoise {
    double steering_angle_deg = 0.05;
    double steering_torque_nm = 0.05;
    double vehicle_speed_mps = 0.01;
    double wheel_speed_radps = 0.02;
    double brake_torque_nm = 3.0;
    double axle_torque_nm = 3.0;
  };

  /// What the license (0x07E) and version (0x07F) reports say.
  struct Identity {
    std::string vin = "2C4RC1BG0JR000001";  ///< 17 characters
    std::string build_date = "2018-11-20";  ///< 10 characters
    std::array<std::uint8_t, 6> mac{{0x00, 0x1B, 0x21, 0x3A, 0x4C, 0x5D}};
    std::uint16_t firmware_major = 1;
    std::uint16_t firmware_minor = 0;
    std::uint16_t firmware_build = 0;
  };

  Longitudinal longitudinal;
  Lateral lateral;
  Steering steering;
  Modules modules;
  SensorNoise noise;
  Identity identity;
};

}  // namespace ulc::params
