// Fluid fields and particles of the ch5 solver for VTK and for figures/plot.py, SI units.
//  - fluid_to_image: .vti point data velocity (m/s) and pressure p − p0 = c_s² (ρ − ρ0) (Pa);
//    points at the lattice nodes, (i + 1/2) Δx from the walls.
//  - particles_to_vtp: the DEM particles (common/dem) with their true density, the fluid force
//    and the body kind (0 PIBM, 1 fixed PIBM point, 2 full-IBM sphere) as `type`.
//  - write_slice: the fluid velocity on the mid-length plane y = L/2 (3D; Fig. 5.4, 5.10) or on
//    the whole lattice (2D; Fig. 5.5-5.6) as CSV.
#pragma once

#include <filesystem>

#include "pibm_solver.hpp"
#include "pfdem/io/vtk.hpp"

namespace pfdem::ch5 {

template <class L>
io::ImageData fluid_to_image(const PibmSolver<L>& solver);

template <class L>
io::PolyData particles_to_vtp(const PibmSolver<L>& solver);

template <class L>
void write_slice(const PibmSolver<L>& solver, const std::filesystem::path& file);

}  // namespace pfdem::ch5
