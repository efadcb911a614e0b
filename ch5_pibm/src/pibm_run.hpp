// A ch5 study: one or more coupled runs of a case file, each in its own run folder (DESIGN §3).
// A case may list [[runs]] (name + "key=value; key=value" overrides in `set`, and in `quick_set`
// those applied after them by --quick): single_particle runs the
// four sizes of Table 5.2, porosity the three arrays of Table 5.3. Each run writes <out>/<name>/;
// <out>/validation.csv gathers the rows of all runs and study-wide tables (Table 5.2) go to
// <out>/series/. A case without [[runs]] writes <out>/. `run.select = "name"` runs one of them
// (needed with --restart, which continues one run). The cost_scaling study times steps instead
// (cost_scaling.hpp).
#pragma once

#include "pfdem/core/cli.hpp"

namespace pfdem::ch5 {

// Loads and checks every run first (nothing is written on bad input), then runs them in order.
// Returns the exit code of the program contract (0, or 3 with --strict when a row FAILs).
int run_study(const RunOptions& options);

}  // namespace pfdem::ch5
