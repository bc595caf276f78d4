#include "apps/lcm/command_input.hpp"

#include <lcm/lcm-cpp.hpp>

#include <cmath>
#include <cstdio>
#include <initializer_list>
#include <utility>

#include "apps/lcm/lcm_open.hpp"

namespace ulc::lcm_io {

namespace {

using Why = LcmRejection::Why;

using Number = std::pair<const char*, double>;
using Boolean = std::pair<const char*, std::int8_t>;

/// Decodes exactly the whole buffer as Msg (fingerprint, length, no trailing bytes).
template <class Msg>
bool decode_whole(const lcm::ReceiveBuffer& rbuf, Msg& msg) noexcept {
  const int size = static_cast<int>(rbuf.data_size);
  return size >= 0 && msg.decode(rbuf.data, 0, size) == size;
}

}  // namespace

std::string to_string(const LcmRejection& r, const char* type_name) {
  char value[32];
  (void)std::snprintf(value, sizeof value, "%g", r.value);  // %g of a double: at most 13 characters
  const std::string field = std::string(type_name) + "." + (r.field != nullptr ? r.field : "");
  switch (r.why) {
    case Why::kNone: return "";
    case Why::kUndecodable:
      return "a message of " + std::string(value) + " bytes that does not decode as ulc_lcm." +
             type_name + " (another type on the channel, or damaged)";
    case Why::kNotFinite: return field + " = " + value + ": must be a finite number";
    case Why::kNegative: return field + " = " + value + ": must be >= 0 (0 asks for the default)";
    case Why::kNotBoolean: return field + " = " + value + ": a boolean must be 0 or 1";
  }
  return "";
}

LcmRejection to_ulc_cmd(const ulc_lcm::ulc_command_t& in, dbw::UlcCmd& out) noexcept {
  for (const auto& [name, v] :
       {Number{"lin_vel_mps", in.lin_vel_mps}, Number{"yaw_cmd", in.yaw_cmd}}) {
    if (!std::isfinite(v)) return {Why::kNotFinite, name, v};
  }
  for (const auto& [name, b] : {Boolean{"curv", in.curv}, Boolean{"park", in.park},
                                Boolean{"shift", in.shift}, Boolean{"steer", in.steer},
                                Boolean{"pedals", in.pedals}, Boolean{"clear", in.clear}}) {
    if (b != 0 && b != 1) return {Why::kNotBoolean, name, static_cast<double>(b)};
  }
  out.lin_vel_mps = in.lin_vel_mps;
  out.yaw_cmd = in.yaw_cmd;
  out.curv = in.curv == 1;
  out.park = in.park == 1;
  out.shift = in.shift == 1;
  out.steer = in.steer == 1;
  out.pedals = in.pedals == 1;
  out.clear = in.clear == 1;
  return {};
}

LcmRejection to_ulc_cfg(const ulc_lcm::ulc_config_t& in, dbw::UlcCfg& out) noexcept {
  for (const auto& [name, v] : {Number{"lin_accel_mps2", in.lin_accel_mps2},
                                Number{"lin_decel_mps2", in.lin_decel_mps2},
                                Number{"lat_accel_mps2", in.lat_accel_mps2},
                                Number{"ang_accel_radps2", in.ang_accel_radps2}}) {
    if (!std::isfinite(v)) return {Why::kNotFinite, name, v};
    if (v < 0.0) return {Why::kNegative, name, v};
  }
  out.lin_accel_mps2 = in.lin_accel_mps2;
  out.lin_decel_mps2 = in.lin_decel_mps2;
  out.lat_accel_mps2 = in.lat_accel_mps2;
  out.ang_accel_radps2 = in.ang_accel_radps2;
  return {};
}

LcmCommandInput::LcmCommandInput(lcm::LCM& lcm, std::string command_channel,
                                 std::string config_channel)
    : lcm_(lcm),
      command_channel_(std::move(command_channel)),
      config_channel_(std::move(config_channel)) {
  command_sub_ = lcm_.subscribe(command_channel_, &LcmCommandInput::on_command, this);
  config_sub_ = lcm_.subscribe(config_channel_, &LcmCommandInput::on_config, this);
  fd_ = lcm_.getFileno();
  if (command_sub_ == nullptr || config_sub_ == nullptr || fd_ < 0) {
    // No handler may be left pointing at an object that never was.
    if (command_sub_ != nullptr) lcm_.unsubscribe(command_sub_);
    if (config_sub_ != nullptr) lcm_.unsubscribe(config_sub_);
    throw LcmOpenError("LCM cannot receive on " + command_channel_ + " and " + config_channel_ +
                       " (for udpm: no receive socket, no multicast membership, or its self "
                       "test failed)");
  }
}

LcmCommandInput::~LcmCommandInput() {
  if (command_sub_ != nullptr) lcm_.unsubscribe(command_sub_);
  if (config_sub_ != nullptr) lcm_.unsubscribe(config_sub_);
}

std::size_t LcmCommandInput::handle(std::int64_t now_ns,
                                    bridge::DirectInputAssembler* assembler) noexcept {
  if (failed_) return 0;
  assembler_ = assembler;
  now_ns_ = now_ns;
  std::size_t handled = 0;
  while (handled < kBatch) {
    const int status = lcm_.handleTimeout(0);
    if (status == 0) break;
    if (status < 0) {
      failed_ = true;
      break;
    }
    ++handled;
  }
  assembler_ = nullptr;
  return handled;
}

void LcmCommandInput::on_command(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  ++command_counts_.received;
  dbw::UlcCmd cmd;
  const LcmRejection r =
      decode_whole(*rbuf, command_msg_)
          ? to_ulc_cmd(command_msg_, cmd)
          : LcmRejection{Why::kUndecodable, nullptr, static_cast<double>(rbuf->data_size)};
  if (!r.ok()) {
    ++command_counts_.rejected;
    last_rejection_ = r;
    last_rejection_is_config_ = false;
    return;
  }
  if (assembler_ == nullptr) {
    ++command_counts_.ignored;
    return;
  }
  assembler_->put_command(cmd, now_ns_);
  ++command_counts_.used;
}

void LcmCommandInput::on_config(const lcm::ReceiveBuffer* rbuf, const std::string&) {
  ++config_counts_.received;
  dbw::UlcCfg cfg;
  const LcmRejection r =
      decode_whole(*rbuf, config_msg_)
          ? to_ulc_cfg(config_msg_, cfg)
          : LcmRejection{Why::kUndecodable, nullptr, static_cast<double>(rbuf->data_size)};
  if (!r.ok()) {
    ++config_counts_.rejected;
    last_rejection_ = r;
    last_rejection_is_config_ = true;
    return;
  }
  if (assembler_ == nullptr) {
    ++config_counts_.ignored;
    return;
  }
  assembler_->put_config(cfg, now_ns_);
  ++config_counts_.used;
}

std::string LcmCommandInput::last_rejection() const {
  if (last_rejection_.ok()) return "";
  return (last_rejection_is_config_ ? config_channel_ : command_channel_) + ": " +
         to_string(last_rejection_, last_rejection_is_config_ ? "ulc_config_t" : "ulc_command_t");
}

}  // namespace ulc::lcm_io
