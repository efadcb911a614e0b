// ch5_pibm — the particulate immersed boundary method (PIBM), thesis chapter 5: D3Q15 (3D) or
// D2Q9 (2D) LBM, each DEM particle one Lagrangian point (force −g A_p, no torque), Hertz-Mindlin
// DEM, and full-IBM spheres beside PIBM particles (hybrid, Fig. 5.15). Per LBM step
// (src/pibm_solver.hpp):
//   read the case (or a checkpoint, --restart)
//   → loop over LBM steps {
//       interpolate f to every particle, momentum exchange   PibmSolver::interpolate
//       DEM sub-steps with the PIBM force (semi-implicit)     PibmSolver::advance_particles
//       spread the force (PIBM points, IBM spheres)           PibmSolver::spread
//       collide and stream with the spread force              PibmSolver::stream_and_collide
//       series, VTK, snapshots, checkpoint                    (src/pibm_run.cpp)
//     } → validation table (src/validation.cpp); the cost study times steps (src/cost_scaling.cpp).
#include "pfdem/core/checkpoint.hpp"
#include "pfdem/core/cli.hpp"
#include "src/pibm_run.hpp"

int main(int argc, char** argv) {
  using namespace pfdem;
  return run_guarded([&] {
    const auto options = parse_command_line(argc, argv, "ch5_pibm", PFDEM_CASES_DIR);
    if (!options) return 0;
    install_stop_handlers();
    return ch5::run_study(*options);
  });
}
