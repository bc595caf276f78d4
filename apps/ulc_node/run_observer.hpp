#pragma once
// Watches the run cycle by cycle: gathers the summary's tracking errors from the simulator's
// truth and draws the progress line on stderr (one line, redrawn in place on a terminal; a new
// line every 5 s of node time otherwise, so logs stay readable). Prints an error (also with
// --quiet) each time another ULC's 0x078 appears on the bus: the node refuses to enable then.

#include <cstdint>
#include <cstdio>
#include <string>

#include "apps/ulc_node/node_loop.hpp"
#include "apps/ulc_node/run_summary.hpp"

namespace ulc::node {

class RunObserver final : public CycleObserver {
 public:
  /// world may be null (no truth); progress false for --quiet. total_s: the planned run length
  /// for the progress line (0 = open-ended).
  RunObserver(const SimWorld* world, bool progress, double total_s);

  void after_cycle(std::int64_t now_ns, const UlcNode& node, bool letting_go) override;
  /// Ends the progress line.
  void finish();

  const ErrorStats& speed_error() const { return speed_; }
  const ErrorStats& yaw_rate_error() const { return yaw_; }

 private:
  void draw(std::int64_t now_ns, const UlcNode& node, bool letting_go);

  const SimWorld* world_;
  bool progress_;
  bool tty_;
  double total_s_;
  std::int64_t first_ns_ = -1;
  std::int64_t next_draw_wall_ns_ = 0;
  std::int64_t next_line_ns_ = 0;
  bool drawn_ = false;
  bool foreign_ulc_ = false;  // the last cycle saw another ULC on the bus
  ErrorStats speed_;
  ErrorStats yaw_;
};

}  // namespace ulc::node
