#pragma once
// The controller's contract: what goes into one 20 ms step and what comes out.
//
// Plain data only. The node (apps/ulc_node), the scenario runner and any autonomy stack that
// links ulc::core fill Inputs from decoded CAN frames and their receive times, call step(), and
// encode Outputs. Nothing here knows about bytes, sockets or clocks.

#include <cstdint>
#include <limits>

#include "ulc/dbw/messages.hpp"

namespace ulc::core {

/// Age of a message that has never been received.
inline constexpr double kNeverReceived = std::numeric_limits<double>::infinity();

/// The latest value of one message and how old it is at the time of the step.
template <class Msg>
struct Stamped {
  Msg msg{};
  double age_s = kNeverReceived;  ///< now - receive time of msg, seconds; infinity if never
  std::uint32_t count = 0;        ///< frames received so far; a change marks a new frame
};

/// What senders other than this ULC command on the bus. Any of these with EN set and fresh
/// means another source is driving that actuator: the ULC yields (preemption).
struct ForeignCommands {
  Stamped<dbw::SteeringCmd> steering;  ///< 0x064 not sent by this ULC
  Stamped<dbw::BrakeCmd> brake;        ///< 0x060 not sent by this ULC
  Stamped<dbw::ThrottleCmd> throttle;  ///< 0x062 not sent by this ULC
};

struct Inputs {
  Stamped<dbw::UlcCmd> command;  ///< 0x076 from the autonomy stack
  Stamped<dbw::UlcCfg> config;   ///< 0x077 from the autonomy stack

  Stamped<dbw::SteeringReport> steering;          ///< 0x065
  Stamped<dbw::WheelSpeedReport> wheel_speed;     ///< 0x06A
  Stamped<dbw::BrakeInfoReport> brake_info;       ///< 0x074
  Stamped<dbw::ThrottleInfoReport> throttle_info;  ///< 0x075
  Stamped<dbw::BrakeReport> brake;                ///< 0x061
  Stamped<dbw::ThrottleReport> throttle;          ///< 0x063
  Stamped<dbw::GearReport> gear;                  ///< 0x067

  ForeignCommands foreign;
};

}  // namespace ulc::core
