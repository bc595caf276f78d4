#include "ulc/scenario/player.hpp"

#include <algorithm>

#include "ulc/dbw/codec.hpp"

namespace ulc::scenario {

Player::Player(const Scenario& scenario) : sc_(scenario) {
  for (std::size_t i = 0; i < sc_.events.size(); ++i) {
    const Event& e = sc_.events[i];
    edges_.push_back({e.t_ns, true, &e});
    if (!e.instantaneous()) {
      edges_.push_back({e.t_ns + e.duration_ns, false, &e});
    }
    if (e.type == Event::Type::kForeignSteering || e.type == Event::Type::kForeignBrake ||
        e.type == Event::Type::kForeignThrottle) {
      foreign_.push_back(i);
    }
  }
  std::stable_sort(edges_.begin(), edges_.end(), [](const EventEdge& a, const EventEdge& b) {
    return a.t_ns != b.t_ns ? a.t_ns < b.t_ns : (!a.start && b.start);
  });
  foreign_next_ns_.resize(foreign_.size());
  foreign_released_.resize(foreign_.size());
  reset();
}

void Player::reset() noexcept {
  next_edge_ = 0;
  command_grid_ns_ = sc_.bits.empty() ? kNever : sc_.bits.front().t0_ns;
  config_grid_ns_ = sc_.configs.empty() ? kNever : sc_.configs.front().t0_ns;
  for (std::size_t k = 0; k < foreign_.size(); ++k) {
    foreign_next_ns_[k] = sc_.events[foreign_[k]].t_ns;
    foreign_released_[k] = 0;
  }
  for (IdCount& c : counts_) c = IdCount{};
  encode_errors_ = 0;
}

void Player::observe(const CanFrame& frame) noexcept {
  std::uint8_t count = 0;
  std::size_t k = 0;
  if (frame.id == dbw::id::kSteeringCmd) {
    dbw::SteeringCmd m;
    if (!dbw::decode(frame, m).ok()) return;
    count = m.count;
    k = 0;
  } else if (frame.id == dbw::id::kBrakeCmd) {
    dbw::BrakeCmd m;
    if (!dbw::decode(frame, m).ok()) return;
    count = m.count;
    k = 1;
  } else if (frame.id == dbw::id::kThrottleCmd) {
    dbw::ThrottleCmd m;
    if (!dbw::decode(frame, m).ok()) return;
    count = m.count;
    k = 2;
  } else {
    return;
  }
  counts_[k].seen = true;
  counts_[k].last_seen = count;
}

std::uint8_t Player::next_count(std::size_t id_index, Event::Counter counter) noexcept {
  IdCount& c = counts_[id_index];
  const std::uint8_t count = counter == Event::Counter::kContinue && c.seen
                                 ? static_cast<std::uint8_t>(c.last_seen + 1)
                                 : c.own++;
  c.seen = true;  // this frame is on the bus too
  c.last_seen = count;
  return count;
}

// The grids run on through command losses; a grid time inside a loss is skipped, not sent.
std::int64_t Player::next_command_ns() const noexcept {
  return command_grid_ns_ < sc_.duration_ns ? command_grid_ns_ : kNever;
}
std::int64_t Player::next_config_ns() const noexcept {
  return config_grid_ns_ < sc_.duration_ns ? config_grid_ns_ : kNever;
}

// The k-th foreign sender's next frame: on its 20 ms grid while the event lasts, then the
// disabling frame at the event's end, then none; nothing at or after the scenario's end.
std::int64_t Player::next_foreign_ns(std::size_t k) const noexcept {
  const Event& e = sc_.events[foreign_[k]];
  const std::int64_t end = e.t_ns + e.duration_ns;
  const std::int64_t t = foreign_next_ns_[k] < end ? foreign_next_ns_[k]
                         : foreign_released_[k]   ? kNever
                                                  : end;
  return t < sc_.duration_ns ? t : kNever;
}

bool Player::next_frame(std::int64_t now_ns, PlayedFrame& out) noexcept {
  for (;;) {
    const std::int64_t cfg_t = next_config_ns();
    const std::int64_t cmd_t = next_command_ns();
    std::int64_t foreign_t = kNever;
    std::size_t foreign_k = 0;
    for (std::size_t k = 0; k < foreign_.size(); ++k) {
      const std::int64_t t = next_foreign_ns(k);
      if (t < foreign_t) {
        foreign_t = t;
        foreign_k = k;
      }
    }
    const std::int64_t t = std::min({cfg_t, cmd_t, foreign_t});
    if (t == kNever || t > now_ns) {
      return false;
    }
    PlayedFrame f;
    f.t_ns = t;
    dbw::EncodeStatus status;
    if (cfg_t == t) {
      config_grid_ns_ += kConfigPeriodNs;
      if (!sc_.configs_sent_at(t)) continue;
      f.kind = PlayedFrame::Kind::kUlcCfg;
      f.ulc_cfg = sc_.config_at(t);
      status = dbw::encode(f.ulc_cfg, f.frame);
    } else if (cmd_t == t) {
      command_grid_ns_ += kCommandPeriodNs;
      if (!sc_.commands_sent_at(t)) continue;
      f.kind = PlayedFrame::Kind::kUlcCmd;
      f.ulc_cmd = sc_.command_at(t);
      status = dbw::encode(f.ulc_cmd, f.frame);
    } else {
      const Event& e = sc_.events[foreign_[foreign_k]];
      // While the event lasts: enabled frames with its value; at its end one disabling frame.
      const bool en = foreign_next_ns_[foreign_k] < e.t_ns + e.duration_ns;
      if (en) {
        foreign_next_ns_[foreign_k] += kForeignPeriodNs;
      } else {
        foreign_released_[foreign_k] = 1;
      }
      const double value = en ? e.value : 0.0;
      if (e.type == Event::Type::kForeignSteering) {
        f.kind = PlayedFrame::Kind::kSteering;
        f.steering.scmd = value;
        f.steering.cmd_type = dbw::SteerCmdType::kAngle;
        f.steering.en = en;
        f.steering.count = next_count(0, e.counter);
        status = dbw::encode(f.steering, f.frame);
      } else if (e.type == Event::Type::kForeignBrake) {
        f.kind = PlayedFrame::Kind::kBrake;
        f.brake.pcmd = value;
        f.brake.cmd_type = dbw::BrakeCmdType::kTorque;
        f.brake.en = en;
        f.brake.count = next_count(1, e.counter);
        status = dbw::encode(f.brake, f.frame);
      } else {  // kForeignThrottle: foreign_ holds nothing else
        f.kind = PlayedFrame::Kind::kThrottle;
        f.throttle.pcmd = value;
        f.throttle.cmd_type = dbw::ThrottleCmdType::kPercent;
        f.throttle.en = en;
        f.throttle.count = next_count(2, e.counter);
        status = dbw::encode(f.throttle, f.frame);
      }
    }
    if (!status.ok()) {
      ++encode_errors_;
      continue;
    }
    out = f;
    return true;
  }
}

bool Player::next_event(std::int64_t now_ns, EventEdge& out) noexcept {
  if (next_edge_ >= edges_.size() || edges_[next_edge_].t_ns > now_ns) {
    return false;
  }
  out = edges_[next_edge_++];
  return true;
}

bool Player::finished() const noexcept {
  if (next_edge_ < edges_.size() && edges_[next_edge_].t_ns < sc_.duration_ns) {
    return false;
  }
  if (next_command_ns() != kNever || next_config_ns() != kNever) {
    return false;
  }
  for (std::size_t k = 0; k < foreign_.size(); ++k) {
    if (next_foreign_ns(k) != kNever) {
      return false;
    }
  }
  return true;
}

}  // namespace ulc::scenario
