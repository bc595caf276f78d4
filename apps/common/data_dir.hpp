#pragma once
// Where a program finds ULC's data: the parameter directory params/ (pacifica.yaml,
// controller.yaml, goal_exceptions.yaml, scenarios/). Looked up in this order:
//   1. $ULC_DATA_DIR/params, when the environment variable ULC_DATA_DIR is set (used as given:
//      a wrong value shows in the loader's error, which names the missing file);
//   2. <directory of the running program>/../share/ulc/params (the relative path is the
//      install's bindir -> datadir/ulc, compiled in), when it exists: an installed program;
//   3. the source tree the program was built from (<source>/params): a program run from its
//      build tree.
// Every program's own option (ulc_node --params, ulc_scenarios --scenarios-dir ...) overrides
// this default. Start-up only: allocates and reads the file system.

#include <string>

namespace ulc::apps {

/// The parameter directory, by the rules above (never empty).
std::string default_params_dir();

}  // namespace ulc::apps
