#include "apps/ulc_node/run_observer.hpp"

#include <unistd.h>

#include "apps/ulc_node/deadline_loop.hpp"

namespace ulc::node {

namespace {
constexpr std::int64_t kRedrawWallNs = 100'000'000;   // terminal: 10 redraws per second
constexpr std::int64_t kLineEveryNs = 5'000'000'000;  // not a terminal: a line per 5 s
}  // namespace

RunObserver::RunObserver(const SimWorld* world, bool progress, double total_s)
    : world_(world), progress_(progress), tty_(isatty(STDERR_FILENO) == 1), total_s_(total_s) {}

void RunObserver::after_cycle(std::int64_t now_ns, const UlcNode& node, bool letting_go) {
  if (first_ns_ < 0) first_ns_ = now_ns;
  const core::Diagnostics& d = node.outputs().diag;
  if (d.supervisor.foreign_ulc_present && !foreign_ulc_) {
    // stderr: the refusal is also in the report and the summary; nowhere else to say it.
    if (progress_ && tty_ && drawn_) (void)std::fputc('\n', stderr);
    if (d.supervisor.foreign_ulc_id == dbw::id::kUlcReport) {
      (void)std::fputs(
          "ulc_node: error: a 0x078 ULC report this node did not send is on the bus: another ULC "
          "(a module's firmware ULC?) is running; refusing to enable any axis while it is there "
          "and for timeouts.foreign_ulc_s after its last 0x078\n",
          stderr);
    } else {
      (void)std::fprintf(stderr,
                   "ulc_node: error: report 0x%03X shows its module enabled although neither this "
                   "node nor any sender on the bus commanded it: another ULC (a module's firmware "
                   "ULC?) is running; refusing to enable any axis while it is there and for "
                   "timeouts.foreign_ulc_s after the last such report\n",
                   static_cast<unsigned>(d.supervisor.foreign_ulc_id));
    }
  }
  foreign_ulc_ = d.supervisor.foreign_ulc_present;
  if (world_ != nullptr) {
    const sim::Truth& truth = world_->car().truth();
    if (d.supervisor.pedals.active) speed_.add(truth.speed_mps - d.reference.speed_mps);
    if (d.supervisor.steering.active) {
      yaw_.add(truth.yaw_rate_radps - d.steering.curvature_ramped_1pm * truth.speed_mps);
    }
  }
  if (progress_) draw(now_ns, node, letting_go);
}

void RunObserver::draw(std::int64_t now_ns, const UlcNode& node, bool letting_go) {
  if (tty_) {
    const std::int64_t wall = monotonic_now_ns();
    if (wall < next_draw_wall_ns_ && !letting_go) return;
    next_draw_wall_ns_ = wall + kRedrawWallNs;
  } else {
    if (now_ns < next_line_ns_) return;
    next_line_ns_ = now_ns + kLineEveryNs;
  }
  const core::Diagnostics& d = node.outputs().diag;
  const BusCounts b = node.bus_counts();
  const double t_s = static_cast<double>(now_ns - first_ns_) * 1e-9;
  char total[32] = "";
  // The progress line on stderr: a failed write or a cut total loses only that line.
  if (total_s_ > 0) (void)std::snprintf(total, sizeof total, "/%.0f", total_s_);
  (void)std::fprintf(stderr,
               "%st %6.1f%s s | v %5.2f ref %5.2f m/s | yaw %+6.3f rad/s | steer %-8s pedals %-8s"
               " %s | rx %llu tx %llu rej %llu%s",
               tty_ ? "\r" : "", t_s, total, d.measurements.speed.speed_mps, d.reference.speed_mps,
               d.measurements.speed.yaw_rate_radps, d.supervisor.steering.active ? "active" : "off",
               d.supervisor.pedals.active ? "active" : "off", core::to_string(d.reference.mode),
               static_cast<unsigned long long>(b.frames_received),
               static_cast<unsigned long long>(b.frames_sent),
               static_cast<unsigned long long>(b.frames_rejected),
               tty_ ? (letting_go ? " | letting go\033[K" : "\033[K") : (letting_go ? " | letting go\n" : "\n"));
  drawn_ = true;
}

void RunObserver::finish() {
  if (progress_ && tty_ && drawn_) (void)std::fputc('\n', stderr);
}

}  // namespace ulc::node
