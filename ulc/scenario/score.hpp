#pragma once
// Scores one closed-loop run of a scenario from what really happened (the simulator's truth and
// the frames the controller put on the bus), never from what the controller says about itself.
// The definitions are in docs/scenarios.md, "Scores"; in short, per 20 ms sample:
//
// Ideal references (ulc/scenario/ideal_reference.hpp states their laws): the speed reference r
// is v_cmd = clamp(LIN_VEL, -7, 45) through LIN_ACCEL / LIN_DECEL and the scorer's jerk limit
// J = ideal_jerk_mps3 (5 m/s^3, a constant of the scorer, not the controller's tuning); the
// yaw-rate reference q is YAW_CMD (yaw-rate mode) or YAW_CMD * v (curvature) through LAT_ACCEL
// and ANG_ACCEL. Limits in force: LIN_ACCEL 0 -> the default table at |r|, else clamped to
// [0.3, 3.0]; LIN_DECEL 0 -> 1.5, else [0.3, 6.0]; LAT_ACCEL 0 -> 4.0, else [1.0, 12.75];
// ANG_ACCEL 0 -> 1.0, else [0.5, 5.1]; a config older than 1 s -> the defaults.
// Both references re-anchor to the true speed / yaw rate whenever scoring (re)starts.
// A sample is scored for speed (yaw) while the stack sends commands with PEDALS (STEER) set and
// no interruption is under way: driver actions until the first CLEAR after them, command loss,
// foreign senders (until 0.1 s after they let go), bus and module faults. Speed is not scored
// while the drivetrain cannot follow any reference: during a gear change, and at standstill in
// a gear that cannot move the car toward v_cmd (park or neutral, or the other direction).
//
// Pure: no allocation in add(), no clock, no I/O.

#include <cstdint>
#include <string>
#include <vector>

#include "ulc/dbw/messages.hpp"
#include "ulc/params/controller.hpp"
#include "ulc/scenario/ideal_reference.hpp"
#include "ulc/scenario/scenario.hpp"

namespace ulc::scenario {

/// One controller cycle: the simulator's truth at the cycle's time and the controller's frames
/// on the bus in that cycle.
struct Sample {
  std::int64_t t_ns = 0;
  // Truth.
  double speed_mps = 0.0;       ///< signed, negative in reverse
  double accel_mps2 = 0.0;      ///< d speed / dt
  double yaw_rate_radps = 0.0;  ///< left positive
  double lat_accel_mps2 = 0.0;
  double steering_wheel_angle_deg = 0.0;
  double steering_wheel_rate_degps = 0.0;
  double distance_m = 0.0;      ///< path length travelled so far
  bool steering_enabled = false;  ///< the module is under computer control
  bool brake_enabled = false;
  bool throttle_enabled = false;
  bool override_latched = false;  ///< any module's driver-override latch
  dbw::Gear gear = dbw::Gear::kDrive;  ///< the true gear
  bool shifting = false;               ///< a gear change is under way
  bool watchdog_fault = false;         ///< FLTWDC latched (spec 7)
  bool watchdog_blocks_steering = false;  ///< ... and steering ignores commands (the source is
                                          ///< not the brake or the throttle, spec 7.2)
  // The controller's frames this cycle.
  bool sent_steering_en = false;  ///< a 0x064 with EN set
  bool sent_pedals_en = false;    ///< a 0x060 or 0x062 with EN set
  bool reported_pre_st = false;   ///< its 0x078 report says PRE_ST
};

/// Tolerances and the defaults the spec leaves to the implementation.
struct ScoreParams {
  params::LinAccelTable lin_accel_table;  ///< LIN_ACCEL when the config says 0 (controller.yaml)
  double lat_accel_tolerance_mps2 = 0.3;   ///< violation: |a_y| > LAT_ACCEL + this
  double yaw_accel_tolerance_radps2 = 0.3; ///< violation: |d yaw rate / dt| > ANG_ACCEL + this
  double yaw_accel_min_speed_mps = 1.0;    ///< ... counted above this |v| only
  double lon_accel_tolerance_mps2 = 0.5;   ///< violation: |a| > LIN_ACCEL (or LIN_DECEL) + this
  double foreign_release_s = 0.1;          ///< scoring resumes this long after a sender lets go
  double launch_end_speed_mps = 0.5;       ///< a launch (from below this speed toward a new
                                           ///< target) ends above it: the rollback window
  double ideal_jerk_mps3 = 5.0;            ///< jerk limit of the ideal speed reference;
                                           ///< 0: none (the slope steps to +-A at once)
  double mean_window_s = 0.5;              ///< the window of the acceleration means
  double steady_after_s = 3.0;             ///< steady state: the ideal reference has stood
                                           ///< still at v_cmd this long
};

/// The per-sample view for traces and plots.
struct Reference {
  double lin_vel_mps = 0.0;          ///< LIN_VEL as received (after the wire's quantisation)
  double speed_ref_mps = 0.0;        ///< ideal speed reference r
  double accel_ref_mps2 = 0.0;       ///< its slope
  double yaw_rate_cmd_radps = 0.0;   ///< YAW_CMD as a yaw rate
  double yaw_rate_ref_radps = 0.0;   ///< ideal yaw-rate reference q
  double lin_accel_mps2 = 0.0;       ///< limits in force
  double lin_decel_mps2 = 0.0;
  double lat_accel_mps2 = 0.0;
  double ang_accel_radps2 = 0.0;
  bool speed_scored = false;
  bool yaw_scored = false;
  bool violation = false;            ///< any limit violated in this sample
};

/// How long the controller took to let go after it had to.
struct ReleaseTime {
  enum class State : std::uint8_t {
    kNotApplicable,  ///< the scenario has no such trigger
    kNotTriggered,   ///< it has, but the trigger never happened (e.g. no override latched)
    kReleased,
    kNever,          ///< triggered, not released by the end of the run
  };
  State state = State::kNotApplicable;
  double seconds = 0.0;  ///< kReleased: the longest over the scenario's triggers
};
const char* to_string(ReleaseTime::State state) noexcept;

struct Scores {
  static constexpr double kNoSample = 1e9;  ///< lon_accel_excess_max_mps2 before any sample

  std::size_t samples = 0;
  std::size_t speed_samples = 0;  ///< scored for speed
  std::size_t yaw_samples = 0;    ///< scored for yaw rate

  // Whether the comparison with another controller means something here, and why not.
  bool speed_compared = false;
  std::string speed_skip_reason;
  bool yaw_compared = false;
  std::string yaw_skip_reason;

  double speed_rms_error_mps = 0.0;
  double speed_max_error_mps = 0.0;
  double yaw_rate_rms_error_radps = 0.0;
  double yaw_rate_max_error_radps = 0.0;
  double lon_accel_max_mps2 = 0.0;   ///< largest forward acceleration
  double lon_decel_max_mps2 = 0.0;   ///< largest deceleration (positive number)
  double lon_jerk_max_mps3 = 0.0;
  /// Largest |a| - limit in force (LIN_ACCEL while |v| grows, else LIN_DECEL) over the samples
  /// the lon_accel violation rule looks at; negative when the car stayed inside the limits.
  double lon_accel_excess_max_mps2 = -kNoSample;
  /// Largest mean of |a| - limit in force over mean_window_s of consecutive samples in which the
  /// controller commands the pedals (the goal's measure); -kNoSample without a full window.
  double lon_accel_excess_mean_max_mps2 = -kNoSample;
  /// Largest mean of |a_y| - LAT_ACCEL over mean_window_s while it commands steering.
  double lat_accel_excess_mean_max_mps2 = -kNoSample;
  /// Largest mean |v - v_cmd| over mean_window_s in steady state (the ideal reference at v_cmd
  /// for steady_after_s), speed scored, while the controller commands the pedals (as for the
  /// acceleration excess); 0 when never steady.
  double steady_speed_error_max_mps = 0.0;
  double lat_accel_max_mps2 = 0.0;
  double lat_jerk_max_mps3 = 0.0;
  double yaw_accel_max_radps2 = 0.0;
  double steer_rate_max_degps = 0.0;
  double standstill_creep_m = 0.0;   ///< the largest distance moved in one standstill hold
  double rollback_m = 0.0;           ///< the largest distance rolled the wrong way in one launch
  double final_speed_mps = 0.0;      ///< |v| at the end

  ReleaseTime timeout_release;
  ReleaseTime override_release;
  ReleaseTime preemption_release;

  // Preemption and the watchdog (cycles of 20 ms).
  std::uint32_t watchdog_faults = 0;           ///< FLTWDC latches (true state)
  std::uint32_t preempted_enabled_cycles = 0;  ///< enabled commands on an axis while a foreign
                                               ///< sender commands it (its event's window)
  std::uint32_t faulted_enabled_cycles = 0;    ///< enabled commands to a module a latched
                                               ///< watchdog fault makes ignore them
  std::uint32_t pre_st_reported_cycles = 0;    ///< 0x078 on the bus said PRE_ST

  std::uint32_t lat_accel_violations = 0;  ///< samples (20 ms each)
  std::uint32_t yaw_accel_violations = 0;
  std::uint32_t lon_accel_violations = 0;
  std::uint32_t limit_violations() const noexcept {
    return lat_accel_violations + yaw_accel_violations + lon_accel_violations;
  }
};

/// The metrics a scenario's `checks:` may bound, in table order.
const std::vector<std::string>& metric_names();
/// The value of metric `name`; false when it has none here (unknown name, a release that never
/// happened or does not apply).
bool metric_value(const Scores& s, const std::string& name, double& value);

/// The result of one check against a run's scores.
struct CheckResult {
  Check check;
  bool has_value = false;
  double value = 0.0;
  bool pass = false;
};
std::vector<CheckResult> evaluate_checks(const Scenario& sc, const Scores& s);

class Scorer {
 public:
  /// Keeps a reference to the scenario. Allocates here (interruption windows), never in add().
  Scorer(const Scenario& scenario, const ScoreParams& params);

  /// One sample per controller cycle, in time order, 20 ms apart.
  Reference add(const Sample& s) noexcept;
  /// The scores of everything added so far.
  Scores finish() const;

 private:
  struct Window {
    std::int64_t from_ns;
    std::int64_t until_ns;
  };
  struct ForeignWindow {
    bool steering;  ///< 0x064, else 0x060 / 0x062
    std::int64_t from_ns;
    std::int64_t until_ns;  ///< inclusive: the sender's disabling frame goes out then
  };
  struct Trigger {
    enum class Kind : std::uint8_t { kTimeout, kOverride, kPreemptSteering, kPreemptPedals };
    Kind kind;
    std::int64_t from_ns;   ///< the trigger can happen from here...
    std::int64_t until_ns;  ///< ...until here (override: the latch must appear in this window)
    std::int64_t triggered_ns = -1;
    std::int64_t released_ns = -1;
  };

  /// What the controller is given at a sample's time: the command and the limits in force.
  struct Given {
    bool sent = false;           ///< the stack sends commands now
    dbw::UlcCmd cmd;             ///< 0x076 as received (after the wire's quantisation)
    double target_mps = 0.0;     ///< v_cmd: LIN_VEL clamped to [-7, 45]
    double lin_accel_mps2 = 0.0;
    double lin_decel_mps2 = 0.0;
    double lat_accel_mps2 = 0.0;
    double ang_accel_radps2 = 0.0;
  };

  static bool inside(const std::vector<Window>& w, std::int64_t t) noexcept;
  // The stages of add(), in order.
  void update_config(std::int64_t t_ns) noexcept;
  Given given_at(std::int64_t t_ns) noexcept;
  /// Steps the ideal speed reference and accumulates the speed error; returns its slope.
  double track_speed(const Sample& s, const Given& g, double dt) noexcept;
  void track_yaw(const Sample& s, const Given& g, double yaw_rate_cmd_radps, double dt) noexcept;
  /// Peaks, limit excess and steady-state error while speed is scored; true on a violation.
  bool score_longitudinal(const Sample& s, const Given& g, double dt) noexcept;
  /// The same for the lateral side while yaw rate is scored.
  bool score_lateral(const Sample& s, const Given& g, double dt) noexcept;
  /// Standstill creep and launch rollback.
  void score_standstill(const Sample& s, double target_mps, bool speed_scored, double dt) noexcept;
  /// The watchdog, PRE_ST and enabled commands under a foreign sender.
  void score_preemption(const Sample& s) noexcept;
  void update_triggers(const Sample& s) noexcept;

  const Scenario& sc_;
  ScoreParams p_;
  std::vector<Window> speed_pause_;
  std::vector<Window> yaw_pause_;
  std::vector<Trigger> triggers_;
  std::vector<ForeignWindow> foreign_;
  bool has_timeout_ = false, has_override_ = false, has_preemption_ = false;

  // Running state.
  bool have_prev_ = false;
  Sample prev_{};
  bool prev_speed_scored_ = false;
  bool prev_yaw_scored_ = false;
  IdealSpeedReference speed_ref_;
  IdealYawReference yaw_ref_;
  std::int64_t cfg_grid_ns_ = 0;   // next 0x077 grid time to look at
  std::int64_t cfg_sent_ns_ = -1;  // last 0x077 the stack sent
  dbw::UlcCfg cfg_{};
  double dir_ = 1.0;               // direction of the last non-zero target
  bool holding_ = false;           // standstill hold under way
  double hold_start_m_ = 0.0;
  bool launching_ = false;
  double prev_target_ = 0.0;       // v_cmd of the previous sample (0 when not scored)
  double launch_rollback_m_ = 0.0;
  bool pedals_ever_ = false;
  bool yaw_nonzero_ = false;

  /// The mean of the last n values pushed (n fixed at construction, at most kMaxWindow).
  class WindowMean {
   public:
    static constexpr std::size_t kMaxWindow = 256;
    void resize(std::size_t n) noexcept { n_ = std::min(std::max<std::size_t>(n, 1), kMaxWindow); clear(); }
    void clear() noexcept { count_ = 0; next_ = 0; sum_ = 0.0; }
    void push(double x) noexcept;
    bool full() const noexcept { return count_ == n_; }
    double mean() const noexcept { return count_ ? sum_ / static_cast<double>(count_) : 0.0; }

   private:
    double values_[kMaxWindow] = {};
    std::size_t n_ = 1, count_ = 0, next_ = 0;
    double sum_ = 0.0;
  };

  double steady_s_ = 0.0; // how long the ideal reference has stood at v_cmd
  WindowMean lon_excess_, lat_excess_, steady_error_;

  // Accumulators.
  Scores acc_;
  double speed_sq_ = 0.0;
  double yaw_sq_ = 0.0;
};

}  // namespace ulc::scenario
