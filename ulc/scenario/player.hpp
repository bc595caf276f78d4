#pragma once
// Plays a Scenario: the part of the autonomy stack (ULC command 0x076 every 20 ms, ULC config
// 0x077 every 200 ms), of other senders on the bus (foreign 0x064 / 0x060 / 0x062 every 20 ms
// while a foreign_* event lasts), and the timeline of events for the simulator.
//
// Pure and real-time safe after construction: time is passed in, nothing reads a clock, the
// polls allocate nothing and throw nothing. The caller polls with non-decreasing now_ns, as often
// as it likes; each poll hands out, one per call and in time order, what fell due at or before
// now_ns, stamped with the time it was due (not the poll time). The canonical loop per step:
//
//   while (player.next_event(now, edge)) apply(edge);   // events first...
//   while (player.next_frame(now, frame)) send(frame);  // ...then the frames due
//
// Schedules (times from the scenario's start):
//   0x076 at t_c + k * 20 ms,  t_c = the first command entry, while t < duration
//   0x077 at t_f + k * 200 ms, t_f = the first config entry, while t < duration
//   both suppressed while a command_loss event lasts (the stack is gone; the grid keeps running,
//   so sending resumes on the first grid time after the loss)
//   foreign frames at t_e + k * 20 ms for t in [t_e, t_e + duration) of each foreign_* event,
//   EN set, then one frame with EN clear (value 0) at t_e + duration: the sender lets go
//   frames due at the same time come out config, command, foreign (in event order).
// Each frame's content is the scenario's state at its own time (Scenario::command_at).
//
// Foreign senders' watchdog COUNT (spec 7.1: a module checks one COUNT sequence per command id,
// it cannot tell senders apart). The player sits on a bus endpoint and is given, through
// observe(), the 0x064 / 0x060 / 0x062 frames the other senders (the controller) put on the bus:
//   counter: continue  each frame's COUNT = the last COUNT seen on its id + 1 (its own frames
//                      count as seen); with nothing seen yet it starts at 0. A preemption-aware
//                      sender: taking over an id from the controller keeps the sequence intact.
//   counter: own       its own sequence per id, 0 in its first frame, +1 per frame: a naive
//                      sender, whose first frame on an id the controller had armed breaks the
//                      sequence (the module latches FLTWDC).

#include <cstdint>
#include <vector>

#include "ulc/common/can_frame.hpp"
#include "ulc/dbw/messages.hpp"
#include "ulc/scenario/scenario.hpp"

namespace ulc::scenario {

/// One frame the scenario puts on the bus: the typed message and its encoding (dbw codec).
struct PlayedFrame {
  enum class Kind : std::uint8_t {
    kUlcCmd,    ///< 0x076, the autonomy stack's command
    kUlcCfg,    ///< 0x077, the autonomy stack's config
    kSteering,  ///< 0x064 from a foreign sender (preemption)
    kBrake,     ///< 0x060 from a foreign sender
    kThrottle,  ///< 0x062 from a foreign sender
  };
  std::int64_t t_ns = 0;  ///< when it is due
  Kind kind = Kind::kUlcCmd;
  dbw::UlcCmd ulc_cmd;         ///< kUlcCmd
  dbw::UlcCfg ulc_cfg;         ///< kUlcCfg
  dbw::SteeringCmd steering;   ///< kSteering
  dbw::BrakeCmd brake;         ///< kBrake
  dbw::ThrottleCmd throttle;   ///< kThrottle
  CanFrame frame;              ///< the message above, encoded

  TimedFrame timed() const noexcept { return TimedFrame{t_ns, frame}; }
};

/// The start or the end of one scenario event.
struct EventEdge {
  std::int64_t t_ns = 0;  ///< event.t_ns at the start, event.t_ns + event.duration_ns at the end
  bool start = true;      ///< false: the event's effect ends now (never for instantaneous ones)
  const Event* event = nullptr;  ///< points into the scenario
};

class Player {
 public:
  /// Keeps a reference: the scenario must outlive the player. Allocates here, never later.
  explicit Player(const Scenario& scenario);

  /// Back to the start of the scenario (forgets what observe() saw).
  void reset() noexcept;

  /// A frame another sender put on the bus. The player keeps the COUNT of every 0x064, 0x060
  /// and 0x062 it is given (for `counter: continue` senders) and ignores everything else,
  /// malformed frames included. No allocation, no exceptions.
  void observe(const CanFrame& frame) noexcept;

  /// The next frame due at or before now_ns, or false when none is due yet. A message the
  /// codec refuses to encode (impossible for a loaded scenario, whose values are range-checked)
  /// is skipped and counted in encode_errors().
  bool next_frame(std::int64_t now_ns, PlayedFrame& out) noexcept;
  /// The next event start or end at or before now_ns (ends before starts at equal times, so a
  /// new action replaces the old one), or false when none is due yet.
  bool next_event(std::int64_t now_ns, EventEdge& out) noexcept;

  /// True once every frame and event edge up to the scenario's end has been handed out.
  bool finished() const noexcept;

  const Scenario& scenario() const noexcept { return sc_; }
  std::uint32_t encode_errors() const noexcept { return encode_errors_; }

 private:
  static constexpr std::int64_t kNever = INT64_MAX;

  std::int64_t next_command_ns() const noexcept;
  std::int64_t next_config_ns() const noexcept;
  std::int64_t next_foreign_ns(std::size_t k) const noexcept;

  const Scenario& sc_;
  std::vector<EventEdge> edges_;          // all edges, sorted, built once
  std::vector<std::size_t> foreign_;      // indices of foreign_* events in sc_.events
  std::vector<std::int64_t> foreign_next_ns_;  // next enabled frame time per foreign_ event
  std::vector<std::uint8_t> foreign_released_;  // its disabling frame has been sent
  std::size_t next_edge_ = 0;
  std::int64_t command_grid_ns_ = kNever;  // next 0x076 grid time (sent or suppressed)
  std::int64_t config_grid_ns_ = kNever;
  // Watchdog COUNT per command id (0: 0x064, 1: 0x060, 2: 0x062).
  struct IdCount {
    std::uint8_t own = 0;        // the next COUNT of a `counter: own` sender
    bool seen = false;           // a frame of this id was on the bus
    std::uint8_t last_seen = 0;  // its COUNT
  };
  std::uint8_t next_count(std::size_t id_index, Event::Counter counter) noexcept;
  IdCount counts_[3];
  std::uint32_t encode_errors_ = 0;
};

}  // namespace ulc::scenario
