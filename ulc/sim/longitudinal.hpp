#pragma once
// Longitudinal plant of the virtual Pacifica: one mass on a grade.
//
// With v the signed speed along the heading (m/s), theta = atan(grade), r the wheel radius:
//   powertrain  T_dem = s_g max(q T_avail(|v|), T_creep(|v|))        (0 in N and P)
//               T_avail(v) = min(T_max, P_max r / v)                  (torque, then power limit)
//               T_creep(v) = T_c max(0, 1 - v / v_fade)               (idle creep)
//               T_axle follows T_dem through a first-order lag tau_p
//   brakes      T_brake follows min(T_brake_dem, T_brake_max) through a first-order lag tau_b
//   forces      F_ext  = T_axle / r - m g sin(theta)                  (drive and gravity)
//               F_res  = T_brake / r + C_rr m g cos(theta)            (friction, opposes motion)
//               F_drag = rho/2 CdA v |v|
//   moving      m dv/dt = F_ext - sign(v) F_res - F_drag; a step that would cross v = 0 stops
//               the car exactly at 0 instead (friction cannot push it backwards)
//   stopped     stays at v = 0 while |F_ext| <= F_res (static friction) or in Park (wheels
//               locked); otherwise breaks away with m dv/dt = F_ext - sign(F_ext) F_res
// where q is the accelerator fraction 0..1 and s_g = +1 in D and L, -1 in R. The lags are
// discretised exactly for a piecewise-constant demand, x += (1 - exp(-dt/tau)) (x_dem - x);
// the speed by explicit Euler at the fixed step dt.

#include <algorithm>
#include <cmath>

#include "ulc/dbw/messages.hpp"
#include "ulc/params/sim.hpp"
#include "ulc/params/vehicle.hpp"

namespace ulc::sim {

/// +1 in D and L, -1 in R, 0 in N, P and none: the direction the powertrain pushes.
inline int gear_direction(dbw::Gear gear) {
  switch (gear) {
    case dbw::Gear::kDrive:
    case dbw::Gear::kLow:
      return 1;
    case dbw::Gear::kReverse:
      return -1;
    case dbw::Gear::kNone:
    case dbw::Gear::kPark:
    case dbw::Gear::kNeutral:
      return 0;
  }
  return 0;
}

struct LongitudinalInput {
  double throttle = 0.0;         ///< accelerator fraction 0..1 (share of available torque)
  double brake_torque_nm = 0.0;  ///< brake torque demand, total of all wheels
  dbw::Gear gear = dbw::Gear::kPark;
};

class LongitudinalModel {
 public:
  static constexpr double kGravity = 9.80665;  ///< m/s^2

  LongitudinalModel(const params::VehicleParams& vehicle, const params::SimParams::Longitudinal& p,
                    double dt_s);

  void step(const LongitudinalInput& in);

  /// Sets the speed (stopped when 0) and clears the actuator lags.
  void reset(double speed_mps);
  void set_grade(double grade);

  /// Axle torque demand for an accelerator fraction at a speed in a gear (pure; s_g applied by
  /// the caller through the sign of the drive force).
  double drive_torque_demand(double throttle, double speed_mps, dbw::Gear gear) const;

  double speed_mps() const { return v_; }
  /// Over the last step (computed when asked: the step itself does not need it).
  double accel_mps2() const { return (v_ - v_prev_) / dt_s_; }
  double distance_m() const { return distance_m_; }  ///< path length travelled, |v| dt summed
  double axle_torque_nm() const { return axle_nm_; }  ///< actual, magnitude
  double axle_torque_demand_nm() const { return axle_dem_nm_; }
  double brake_torque_nm() const { return brake_nm_; }  ///< actual
  double brake_torque_demand_nm() const { return brake_dem_nm_; }
  bool stopped() const { return stopped_; }
  double grade() const { return grade_; }

 private:
  params::VehicleParams vehicle_;
  params::SimParams::Longitudinal p_;
  double dt_s_;
  double power_alpha_;
  double brake_alpha_;
  double drag_coef_;  ///< rho/2 CdA

  double grade_;
  double sin_theta_ = 0.0;  ///< sin(atan(grade_)), computed when the grade is set
  double cos_theta_ = 1.0;  ///< cos(atan(grade_))
  // The forces that change only with the grade, computed when it is set (the same products
  // in the same order as written out in step(), so the same bits).
  double gravity_force_n_ = 0.0;  ///< m g sin(theta)
  double rolling_force_n_ = 0.0;  ///< C_rr m g cos(theta)
  double v_ = 0.0;
  double v_prev_ = 0.0;  ///< v_ before the last step
  double distance_m_ = 0.0;
  double axle_nm_ = 0.0;
  double axle_dem_nm_ = 0.0;
  double brake_nm_ = 0.0;
  double brake_dem_nm_ = 0.0;
  bool stopped_ = true;
};

// Inline: once per 1 ms step of the simulator.
inline double LongitudinalModel::drive_torque_demand(double throttle, double speed_mps,
                                                     dbw::Gear gear) const {
  if (gear_direction(gear) == 0) {
    return 0.0;
  }
  const double v = std::abs(speed_mps);
  const double q = std::clamp(throttle, 0.0, 1.0);
  const double power_limited = v > 0.0 ? vehicle_.max_drive_power_w * vehicle_.wheel_radius_m / v
                                       : vehicle_.max_drive_torque_nm;
  const double available = std::min(vehicle_.max_drive_torque_nm, power_limited);
  const double creep = p_.creep_torque_nm * std::max(0.0, 1.0 - v / p_.creep_fade_speed_mps);
  return std::max(q * available, creep);
}

}  // namespace ulc::sim
