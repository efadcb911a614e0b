// Outputs of the ch3 runs (DESIGN §3): series/*.csv, vtk/*.vtr (+ .pvd), validation rows.
// Column names carry their units; the files are described in ch3_dns_dem/README.md.
#pragma once

#include <memory>
#include <vector>

#include "duct_case.hpp"
#include "mms.hpp"
#include "pfdem/io/run_folder.hpp"
#include "pfdem/io/table.hpp"
#include "pfdem/io/vtk.hpp"
#include "statistics.hpp"
#include "time_integration.hpp"

namespace pfdem::ch3 {

// series/mms.csv (Fig. 3.1) and its validation rows (observed order ≥ 1.9).
void write_mms(const io::RunFolder& folder, const std::vector<MmsPoint>& points,
               io::ValidationTable& validation);

class DuctOutput {
 public:
  // `restart_time` ≥ 0 keeps the history rows and snapshots up to that time.
  DuctOutput(const io::RunFolder& folder, const DuctCase& c, double restart_time);
  // One row of series/history.csv: t, Δt, κ, bulk velocity, wall shear, u_τ, kinetic energy,
  // max divergence (absolute and relative to u_max/Δx).
  void history(const FractionalStep& dns);
  void history(const HistoryValues& h);
  // vtk/flow_NNNN.vtr: cell-centred velocity, pressure [Pa] and vorticity.
  void snapshot(const FractionalStep& dns);
  // series/profiles_z*.csv, series/secondary_flow.csv, series/two_point.csv and
  // vtk/mean_cross_section.vtr.
  void statistics(const DuctStatistics& stats, const FractionalStep& dns) const;
  int snapshots_written() const { return snapshot_index_; }
  void set_snapshot_index(int index) { snapshot_index_ = index; }
  double max_relative_divergence() const { return max_rel_div_; }

 private:
  const io::RunFolder& folder_;
  const DuctCase& case_;
  io::CsvWriter history_;
  io::PvdSeries flow_series_;
  int snapshot_index_ = 0;
  double max_rel_div_ = 0;
};

// Validation rows of the duct (thesis Table 3.1, Gavrilakis 1992).
void validate_duct(const DuctCase& c, const DuctStatistics& stats, const DuctOutput& out,
                   const FractionalStep& dns, io::ValidationTable& validation);

}  // namespace pfdem::ch3
