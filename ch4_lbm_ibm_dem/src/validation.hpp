// Validation rows of each ch4 study (DESIGN §3 validation.csv), computed from the run's series
// (so a restarted run validates the whole history). Every row compares a measured number with a
// published one, with the tolerance we judge honest; where we do not match, the row says FAIL.
//   cavity_settling: Re_max and v_max vs Wan & Turek (2006) / Glowinski et al. (2001); a
//                    plateau of steady settling velocity before the wall slows the disc; the
//                    drag coefficient the force balance implies at v_max (INFO).
//   ten_cate:        terminal velocity vs ten Cate et al. (2002), Table 1 (3D sphere; we are 2D),
//                    and across the runs the order E1 < E2 < E3 < E4 (the thesis's trend).
//   gondret:         restitution vs Gondret et al. (2002) through the fit of Legendre et al.
//                    (2006), e = e_dry exp(−35/St); impact Stokes number.
//   dkt:             kissing time, then tumbling, vs Niu et al. (2006) as plotted in thesis
//                    Fig. 4.10-4.12; surface gap while kissing.
//   sediment:        maximum overlap, bed height at the end (Feng & Michaelides 2004 give only
//                    figures: INFO).
#pragma once

#include "coupled_case.hpp"
#include "pfdem/io/table.hpp"

namespace pfdem::ch4 {

struct RunRecord {
  io::CsvData particles;  // series/particles.csv
  io::CsvData summary;    // series/summary.csv
  double max_overlap_ratio = 0;
  double end_time_s = 0;  // the time the run reached
};

// Appends the study's rows; `prefix` names the run in a multi-run case ("E1: ").
void validate(const CoupledCase& c, const RunRecord& record, const std::string& prefix,
              io::ValidationTable& table);
// Rows that compare the runs of one multi-run case (ten_cate_2d: the order of E1-E4).
void validate_across_runs(const std::vector<const CoupledCase*>& cases,
                          const std::vector<const RunRecord*>& records, io::ValidationTable& table);

}  // namespace pfdem::ch4
