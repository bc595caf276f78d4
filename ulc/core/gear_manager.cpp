#include "ulc/core/gear_manager.hpp"

namespace ulc::core {
namespace {

bool is_forward(dbw::Gear g) noexcept { return g == dbw::Gear::kDrive || g == dbw::Gear::kLow; }

}  // namespace

GearOutput GearManager::update(const GearInput& in, double dt) noexcept {
  GearOutput out;
  const dbw::Gear g = in.gear;
  out.direction = g == dbw::Gear::kReverse ? -1.0 : 1.0;
  out.drive_allowed = is_forward(g) || g == dbw::Gear::kReverse;
  if (is_forward(g)) {
    out.target_mps = in.lin_vel_mps > 0.0 ? in.lin_vel_mps : 0.0;
  } else if (g == dbw::Gear::kReverse) {
    out.target_mps = in.lin_vel_mps < 0.0 ? in.lin_vel_mps : 0.0;
  }
  out.gated = out.target_mps != in.lin_vel_mps;

  // The gear the target wants, if the current one does not serve it.
  dbw::Gear want = dbw::Gear::kNone;
  if (in.lin_vel_mps > 0.0 && !is_forward(g)) want = dbw::Gear::kDrive;
  if (in.lin_vel_mps < 0.0 && g != dbw::Gear::kReverse) want = dbw::Gear::kReverse;
  if (g == dbw::Gear::kPark && !in.park_allowed) want = dbw::Gear::kNone;

  if (s_.cooldown_s > 0.0) s_.cooldown_s -= dt;
  if (!in.shift_active || want == dbw::Gear::kNone || s_.cooldown_s > 0.0) {
    out.completed = s_.pending != dbw::Gear::kNone && s_.pending == g;
    s_.pending = dbw::Gear::kNone;
    s_.sending_s = 0.0;
    return out;
  }
  if (s_.pending != want) {
    s_.pending = want;
    s_.sending_s = 0.0;
    out.started = true;
  }
  out.pending = s_.pending;
  if (in.held) {
    out.send = true;
    out.command = s_.pending;
    s_.sending_s += dt;
    if (s_.sending_s >= p_.shift_timeout_s) {
      out.timed_out = true;
      s_.pending = dbw::Gear::kNone;
      s_.sending_s = 0.0;
      s_.cooldown_s = p_.shift_timeout_s;
    }
  }
  return out;
}

}  // namespace ulc::core
