#pragma once
// ulc_node's LCM command input: ulc_lcm::ulc_command_t and ulc_config_t
// (apps/lcm/ulc_command.lcm) from two LCM channels into the InputAssembler's command and config
// slots, for autonomy stacks that speak LCM rather than CAN.
//
// handle(now_ns, assembler) takes the messages LCM has queued, at most kBatch per call (a flood
// cannot hold up a cycle; the rest wait for the next wake-up, LCM's descriptor stays readable).
// Each message on a channel is:
//   rejected  if it does not decode as the channel's type (another type, damaged, trailing
//             bytes), or holds a number that is not finite, a limit below 0, or a boolean byte
//             other than 0 and 1: counted and dropped whole, never half-used; the previous command
//             stays in force and keeps ageing, so a stack that sends only bad messages times out
//             like one that went silent
//   else      given to DirectInputAssembler::put_command / put_config stamped now_ns (the time
//             it is handled) and used; with no assembler (the command source is the bus:
//             ulc_node --command-source can) counted as ignored
//
// Real-time rules: handle() allocates nothing of its own and throws nothing (messages decode into
// members; a rejection keeps pointers to literals, formatted only by to_string()). Inside LCM:
// udpm's receive thread queues packets in its preallocated ring buffer, memq (tests) allocates
// per message, and LCM's C++ wrapper copies each channel name into a std::string (no allocation
// for names of up to 15 characters).

#include <cstddef>
#include <cstdint>
#include <string>

#include "ulc/bridge/input_assembler.hpp"
#include "ulc/dbw/messages.hpp"
#include "ulc_lcm/ulc_command_t.hpp"
#include "ulc_lcm/ulc_config_t.hpp"

namespace lcm {
class LCM;
class Subscription;
struct ReceiveBuffer;
}  // namespace lcm

namespace ulc::lcm_io {

/// Why a message was rejected (why == kNone: it was not).
struct LcmRejection {
  enum class Why : std::uint8_t {
    kNone = 0,
    kUndecodable,  ///< not the channel's type (fingerprint), too short, or trailing bytes
    kNotFinite,    ///< a number is NaN or infinite
    kNegative,     ///< a limit below 0 (0 asks for the default)
    kNotBoolean,   ///< a boolean byte other than 0 or 1
  };
  Why why = Why::kNone;
  const char* field = nullptr;  ///< the field at fault (not for kUndecodable)
  double value = 0.0;           ///< its value; for kUndecodable the message's size in bytes

  bool ok() const noexcept { return why == Why::kNone; }
};

/// e.g. "ulc_command_t.lin_vel_mps = nan: must be a finite number".
std::string to_string(const LcmRejection& r, const char* type_name);

/// Checks an LCM command and converts it to the 0x076 message. `out` is written only when the
/// result is ok().
LcmRejection to_ulc_cmd(const ulc_lcm::ulc_command_t& in, dbw::UlcCmd& out) noexcept;
/// Checks an LCM config and converts it to the 0x077 message (0 stays 0: the default).
LcmRejection to_ulc_cfg(const ulc_lcm::ulc_config_t& in, dbw::UlcCfg& out) noexcept;

/// What became of the messages on one channel: received = used + rejected + ignored.
struct LcmChannelCounts {
  std::uint64_t received = 0;  ///< messages handled
  std::uint64_t used = 0;      ///< handed to the controller
  std::uint64_t rejected = 0;  ///< malformed or invalid: dropped whole
  std::uint64_t ignored = 0;   ///< valid, but the command source is the bus
};

class LcmCommandInput {
 public:
  /// Messages handled per handle() call at most.
  static constexpr std::size_t kBatch = 32;

  /// Subscribes to both channels on `lcm` (which must outlive this object). Throws LcmOpenError
  /// if LCM cannot receive (for udpm: no receive socket, multicast membership or self test).
  LcmCommandInput(lcm::LCM& lcm, std::string command_channel, std::string config_channel);
  ~LcmCommandInput();
  LcmCommandInput(const LcmCommandInput&) = delete;
  LcmCommandInput& operator=(const LcmCommandInput&) = delete;

  /// LCM's descriptor: readable when a message waits. -1 after LCM failed (see failed()).
  int fd() const noexcept { return failed_ ? -1 : fd_; }

  /// Handles up to kBatch waiting messages, each stamped now_ns, into `assembler`; null: the
  /// command source is the bus, valid messages are counted as ignored. Never blocks. Returns
  /// the number handled.
  std::size_t handle(std::int64_t now_ns, bridge::DirectInputAssembler* assembler) noexcept;

  /// LCM reported an error while handling: the input is dead (fd() is -1), the command ages.
  bool failed() const noexcept { return failed_; }
  const LcmChannelCounts& command_counts() const noexcept { return command_counts_; }
  const LcmChannelCounts& config_counts() const noexcept { return config_counts_; }
  /// The latest rejection, e.g. "ULC_COMMAND: ulc_command_t.yaw_cmd = inf: must be a finite
  /// number"; empty if none.
  std::string last_rejection() const;

  const std::string& command_channel() const noexcept { return command_channel_; }
  const std::string& config_channel() const noexcept { return config_channel_; }

 private:
  void on_command(const lcm::ReceiveBuffer* rbuf, const std::string& channel);
  void on_config(const lcm::ReceiveBuffer* rbuf, const std::string& channel);

  lcm::LCM& lcm_;
  std::string command_channel_;
  std::string config_channel_;
  lcm::Subscription* command_sub_ = nullptr;
  lcm::Subscription* config_sub_ = nullptr;
  int fd_ = -1;
  bool failed_ = false;

  // Valid during handle() only.
  bridge::DirectInputAssembler* assembler_ = nullptr;
  std::int64_t now_ns_ = 0;

  ulc_lcm::ulc_command_t command_msg_{};
  ulc_lcm::ulc_config_t config_msg_{};
  LcmChannelCounts command_counts_;
  LcmChannelCounts config_counts_;
  LcmRejection last_rejection_;
  bool last_rejection_is_config_ = false;
};

}  // namespace ulc::lcm_io
