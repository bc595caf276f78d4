#include "ulc/core/grade_estimator.hpp"

#include <algorithm>
#include <cmath>

#include "ulc/core/bicycle_model.hpp"
#include "ulc/core/limits.hpp"

namespace ulc::core {
namespace {
constexpr double kReleasedNm = 50.0;      // brake torque that counts as released
constexpr double kStandingRateMps3 = 10.0;
constexpr double kSettledNm = 150.0;  // how fast the static band moves the estimate
constexpr double kBreakawayMps = 0.03;  // |v| that tells the direction of a breakaway (noise x6)
}  // namespace

ResistanceModel::ResistanceModel(const params::VehicleParams& v,
                                 const params::SpeedControlParams& p) noexcept
    : mass_kg(v.mass_kg),
      drag_coeff_kgpm(0.5 * p.air_density_kgpm3 * v.drag_area_m2),
      roll_force_n(v.rolling_resistance * v.mass_kg * kGravity_mps2),
      roll_speed_mps(p.roll_speed_mps) {}

double ResistanceModel::force_n(double speed_mps) const noexcept {
  const double roll = roll_force_n * clamp_abs(speed_mps / roll_speed_mps, 1.0).value;
  return drag_coeff_kgpm * speed_mps * std::fabs(speed_mps) + roll;
}

double lag_step(double dt, double tau_s) noexcept { return tau_s > 0.0 ? 1.0 - std::exp(-dt / tau_s) : 1.0; }

GradeEstimator::GradeEstimator(const params::VehicleParams& v,
                               const params::SpeedControlParams& p) noexcept
    : model_(v, p),
      wheel_radius_m_(v.wheel_radius_m),
      accel_filter_s_(p.accel_filter_s),
      grade_filter_s_(p.grade_filter_s),
      min_speed_mps_(p.grade_min_speed_mps),
      max_grade_mps2_(p.max_grade * kGravity_mps2),
      powertrain_lag_(p.powertrain_lag_s) {}

void GradeEstimator::reset() noexcept {
  have_model_ = false;
  push_f_mps2_ = 0.0;
  drag_f_ = 0.0;
  grade_mps2_ = 0.0;
  moving_s_ = 0.0;
  for (Band& b : bands_) b = Band{};
  band_next_ = 0;
  standing_steps_ = 0;
  breakaway_ = Band{};
  breakaway_pending_ = false;
}

GradeEstimator::Result GradeEstimator::update(const Input& in, double dt) noexcept {
  Result r;
  const double speed_mps = in.speed_mps;
  const double accel_meas_mps2 = in.accel_meas_mps2;
  const double axle_torque_nm = in.axle_torque_nm;
  const double brake_torque_nm = in.brake_torque_nm;
  const double direction = in.direction;
  if (!in.valid) {
    have_model_ = false;  // the lag restarts with the data; the estimate itself is kept
    r.grade_accel_mps2 = grade_mps2_;
    r.known = moving_s_ >= grade_filter_s_;
    return r;
  }
  if (!have_model_) {
    axle_torque_lagged_nm_ = axle_torque_nm;
  } else if (dt > 0.0) {
    axle_torque_lagged_nm_ += powertrain_lag_(dt) * (axle_torque_nm - axle_torque_lagged_nm_);
  }
  const double force_n = direction * axle_torque_lagged_nm_ / wheel_radius_m_ -
                         sign_of(speed_mps) * brake_torque_nm / wheel_radius_m_ -
                         model_.force_n(speed_mps);
  const double push = force_n / model_.mass_kg;
  const double drag = speed_mps * std::fabs(speed_mps) / model_.mass_kg;
  if (!have_model_) {
    // Start level with the measurement, not at a jump.
    push_f_mps2_ = (accel_meas_mps2 + in.extra_drag_kgpm * drag) / in.accel_gain;
    drag_f_ = drag;
    have_model_ = true;
  } else if (dt > 0.0) {
    const double w = dt / (accel_filter_s_ + dt);
    push_f_mps2_ += w * (push - push_f_mps2_);
    drag_f_ += w * (drag - drag_f_);
  }
  const double model_accel_f_mps2 = in.accel_gain * push_f_mps2_ - in.extra_drag_kgpm * drag_f_;
  r.push_mps2 = push_f_mps2_;
  r.drag_per_mass = drag_f_;
  // While the axle torque is far from its demand the residual mostly measures the error of the
  // assumed lag; the estimate waits until the torque has (nearly) settled.
  const bool settled = std::fabs(axle_torque_nm - axle_torque_lagged_nm_) <= kSettledNm;
  r.torque_settled = settled;
  // Moving: fast enough for the wheel speeds' noise, or slower with the brake released (then
  // the sign of the measured speed does not matter to the model).
  const bool moving = !in.stationary && (std::fabs(speed_mps) >= min_speed_mps_ || brake_torque_nm <= kReleasedNm);
  if (dt > 0.0 && moving && settled) {
    const double residual = model_accel_f_mps2 - accel_meas_mps2;
    grade_mps2_ += dt / (grade_filter_s_ + dt) * (residual - grade_mps2_);
    moving_s_ = std::min(moving_s_ + dt, grade_filter_s_);
  }
  // Standing in gear: static friction (brake and rolling resistance) balances the drive and the
  // slope, |d T_axle / r - m g sin(theta)| <= T_brake / r + F_roll, so the slope lies in a band
  // around the drive force. On a hill launch with the slope not yet known, the band's edge
  // pushes the estimate up as the drive builds, until the car moves. The band of kBandDelay
  // steps ago is used, and only while the car has stood ever since: STATNRY shows a breakaway
  // up to a report period late, and a band from a moving car would be wrong.
  const bool standing = in.in_gear && in.stationary;
  const double drive_n = direction * axle_torque_lagged_nm_ / wheel_radius_m_;
  const double friction_n = brake_torque_nm / wheel_radius_m_ + model_.roll_force_n;
  const double mass_kg = model_.mass_kg / in.accel_gain;  // the effective mass
  const Band band{(drive_n - friction_n) / mass_kg, (drive_n + friction_n) / mass_kg};
  // Breakaway (header): the bound of the band the car broke away from.
  if (standing_steps_ > kBandDelay && !standing && dt > 0.0) {
    breakaway_ = bands_[(band_next_ + kBandDelay - 1) % kBandDelay];  // the step before
    breakaway_pending_ = true;
  }
  if (standing) breakaway_pending_ = false;
  if (breakaway_pending_ && moving_s_ < grade_filter_s_ && std::fabs(speed_mps) >= kBreakawayMps) {
    const double bound = speed_mps > 0.0 ? std::min(grade_mps2_, breakaway_.lo) : std::max(grade_mps2_, breakaway_.hi);
    if (bound != grade_mps2_) {
      grade_mps2_ = bound;  // clamped to max_grade below
      moving_s_ = grade_filter_s_;
      r.breakaway = true;
    }
    breakaway_pending_ = false;
  }
  standing_steps_ = standing && dt > 0.0 ? std::min(standing_steps_ + 1, kBandDelay + 1) : 0;
  if (standing_steps_ > kBandDelay && moving_s_ < grade_filter_s_) {
    const Band& old = bands_[band_next_];  // kBandDelay steps ago
    const double inside = clamp_to(grade_mps2_, old.lo, old.hi).value;
    grade_mps2_ = step_toward(grade_mps2_, inside, kStandingRateMps3 * dt).value;
  }
  if (dt > 0.0) {
    bands_[band_next_] = band;
    band_next_ = (band_next_ + 1) % kBandDelay;
  }
  const Limited g = clamp_abs(grade_mps2_, max_grade_mps2_);
  grade_mps2_ = g.value;
  r.grade_accel_mps2 = g.value;
  r.clamped = g.acted;
  r.known = moving_s_ >= grade_filter_s_;
  return r;
}

}  // namespace ulc::core
