#include "ulc/bridge/output_encoder.hpp"

namespace ulc::bridge {

namespace {

// The command with control handed back: EN, CLEAR and IGNORE off, no value.
dbw::SteeringCmd disabled(dbw::SteeringCmd c) {
  c.en = c.clear = c.ignore = false;
  c.scmd = 0.0;
  return c;
}
dbw::BrakeCmd disabled(dbw::BrakeCmd c) {
  c.en = c.clear = c.ignore = false;
  c.pcmd = 0.0;
  return c;
}
dbw::ThrottleCmd disabled(dbw::ThrottleCmd c) {
  c.en = c.clear = c.ignore = false;
  c.pcmd = 0.0;
  return c;
}

}  // namespace

void OutputEncoder::note(const dbw::EncodeStatus& status) noexcept {
  if (status.saturated()) {
    ++counters_.saturated;
    counters_.last_saturated = status.first_saturated;
  }
}

template <class Cmd>
void OutputEncoder::push_command(Cmd cmd, CycleFrames& out, bool& ever_sent, Cmd& last) noexcept {
  CanFrame& frame = out.frames[out.count];
  dbw::EncodeStatus status = dbw::encode(cmd, frame);
  if (!status.ok()) {
    ++counters_.refused;
    counters_.last_refused = status.refused;
    cmd = disabled(cmd);
    status = dbw::encode(cmd, frame);
    if (!status.ok()) return;  // an undefined enum even when disabled: nothing sane to send
  }
  note(status);
  ++out.count;
  ++counters_.frames;
  ever_sent = true;
  last = cmd;
}

template <class Msg>
void OutputEncoder::push_or_drop(const Msg& msg, CycleFrames& out) noexcept {
  CanFrame& frame = out.frames[out.count];
  const dbw::EncodeStatus status = dbw::encode(msg, frame);
  if (!status.ok()) {
    ++counters_.refused;
    counters_.last_refused = status.refused;
    return;
  }
  note(status);
  ++out.count;
  ++counters_.frames;
}

CycleFrames OutputEncoder::encode(const core::Outputs& out) noexcept {
  CycleFrames frames;
  if (out.send_steering) push_command(out.steering, frames, steering_sent_, last_steering_);
  if (out.send_brake) push_command(out.brake, frames, brake_sent_, last_brake_);
  if (out.send_throttle) push_command(out.throttle, frames, throttle_sent_, last_throttle_);
  if (out.send_gear) push_or_drop(out.gear, frames);
  push_or_drop(out.report, frames);
  return frames;
}

CycleFrames OutputEncoder::release() noexcept {
  CycleFrames frames;
  if (steering_sent_) {
    dbw::SteeringCmd c = disabled(last_steering_);
    ++c.count;
    push_command(c, frames, steering_sent_, last_steering_);
  }
  if (brake_sent_) {
    dbw::BrakeCmd c = disabled(last_brake_);
    ++c.count;
    push_command(c, frames, brake_sent_, last_brake_);
  }
  if (throttle_sent_) {
    dbw::ThrottleCmd c = disabled(last_throttle_);
    ++c.count;
    push_command(c, frames, throttle_sent_, last_throttle_);
  }
  return frames;
}

}  // namespace ulc::bridge
