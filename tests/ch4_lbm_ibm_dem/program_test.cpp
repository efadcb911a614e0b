// The program contract and the chapter's physics checks of ch4_lbm_ibm_dem: bad input exits 2
// naming the key; a single disc reaches a steady settling velocity and the DKT discs kiss and
// then tumble (rows of the quick runs' validation.csv); a coupled run (fluid + IBM + DEM with
// contacts) stopped and restarted from its checkpoint ends bit-identical to the uninterrupted one;
// a blow-up names what, when and the last good checkpoint, which exists.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "../support/program_runner.hpp"

namespace {

namespace fs = std::filesystem;

using Result = pfdem::testing::ProgramResult;

// Runs the chapter program.
Result run(const std::string& args) {
  return pfdem::testing::run_program(CH4_EXECUTABLE, args);
}
std::string scratch(const std::string& name) { return pfdem::testing::scratch_folder(CH4_SCRATCH, name); }
std::string bytes(const fs::path& file) { return pfdem::testing::file_bytes(file); }

// The status of the validation row whose quantity contains `quantity`.
std::string row_status(const fs::path& validation, const std::string& quantity) {
  std::ifstream in(validation);
  std::string line;
  while (std::getline(in, line))
    if (line.find(quantity) != std::string::npos) {
      std::printf("%s\n", line.c_str());
      return line.substr(line.rfind(',') + 1);
    }
  return "missing";
}

TEST(Ch4Program, ListsCases) {
  const Result r = run("--list");
  EXPECT_EQ(r.code, 0);
  for (const char* c : {"cavity_settling", "ten_cate_2d", "gondret_bounce", "dkt", "sediment_504"})
    EXPECT_NE(r.output.find(c), std::string::npos) << c;
}

TEST(Ch4Program, BadInputExitsTwoNamingTheKey) {
  struct Bad {
    std::string args, key;
  } cases[] = {
      {"--set lattice.tau=0.5", "lattice.tau"},                      // τ ≤ 1/2
      {"--set lattice.taux=0.7", "lattice.taux"},                    // unknown key
      {"--set dem.timestep=\\\"fast\\\"", "dem.timestep"},           // not a choice
      {"--set particles[0].positions=[[0.0,0.04]]", "particle 0"},   // disc outside the box
      {"--set dem.safety=2.0", "dem.safety"},                        // DEM step above Rayleigh
  };
  for (const auto& c : cases) {
    const std::string out = scratch("bad");
    const Result r = run("--case cavity_settling --quick " + c.args + " --out " + out);
    EXPECT_EQ(r.code, 2) << c.args << "\n" << r.output;
    EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(fs::path(out) / "case.toml")) << "bad input must not start a run";
  }
}

// A run that blows up (here: 60 × gravity slams the disc into the bottom wall, overlap > 10 % of
// a radius, at t ≈ 0.03 s) exits 1 saying what, when, and which checkpoint is the last good one,
// and that checkpoint exists (one is written at the start). Which check fires first, the overlap
// or the disc leaving the box, is decided by round-off (the disc starts on the cavity's axis of
// symmetry and the blow-up amplifies the asymmetry): either is a correct report.
TEST(Ch4Program, BlowUpReportsAndKeepsTheLastGoodCheckpoint) {
  const std::string out = scratch("blowup");
  const Result r = run("--case cavity_settling --quick --set lattice.ny=100 "
                       "--set particles[0].positions=[[0.01,0.015]] --set fluid.gravity=[0.0,-600.0] "
                       "--set run.snapshots=[] --out " + out);
  std::printf("%s\n", r.output.c_str());
  ASSERT_EQ(r.code, 1) << r.output;
  EXPECT_TRUE(r.output.find("run failed: overlap reached") != std::string::npos ||
              r.output.find("run failed: particle 0 left the domain") != std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("t = "), std::string::npos) << r.output;
  const size_t at = r.output.find("last good checkpoint: ");
  ASSERT_NE(at, std::string::npos) << r.output;
  EXPECT_TRUE(fs::exists(fs::path(out) / "checkpoint" / "latest.chk")) << r.output;
}

TEST(Ch4Program, SingleDiscReachesSteadySettlingVelocity) {
  const fs::path v = fs::path(CH4_RUNS) / "cavity_settling-quick" / "validation.csv";
  if (!fs::exists(v)) {
    const Result r = run("--case cavity_settling --quick --threads 2 --overwrite --out " +
                         (fs::path(CH4_RUNS) / "cavity_settling-quick").string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  EXPECT_EQ(row_status(v, "steady settling plateau"), "PASS");
  EXPECT_EQ(row_status(v, "maximum overlap"), "PASS");
}

TEST(Ch4Program, DktDiscsKissThenTumble) {
  const fs::path v = fs::path(CH4_RUNS) / "dkt-quick" / "validation.csv";
  if (!fs::exists(v)) {
    const Result r = run("--case dkt --quick --threads 2 --overwrite --out " +
                         (fs::path(CH4_RUNS) / "dkt-quick").string());
    ASSERT_EQ(r.code, 0) << r.output;
  }
  EXPECT_EQ(row_status(v, "dem: discs kiss, then tumble"), "PASS");
  EXPECT_EQ(row_status(v, "lj: discs kiss, then tumble"), "PASS");
}

// Two discs dropped onto the floor of a small cavity, so the restart happens while the DEM
// contact (with its tangential history) and the fluid are both active.
TEST(Ch4Program, CoupledRestartIsBitIdentical) {
  const std::string base =
      "--case cavity_settling --quick --set lattice.ny=100 --set run.snapshots=[] "
      "--set particles[0].positions=[[0.01,0.0016],[0.0135,0.0105]] --set run.checkpoint_every=100000 --set run.field_every=0.1 ";
  const std::string straight = scratch("straight"), split = scratch("split");
  ASSERT_EQ(run(base + "--set run.end_time=0.2 --out " + straight).code, 0);
  ASSERT_EQ(run(base + "--set run.end_time=0.1 --out " + split).code, 0);
  const Result resumed =
      run(base + "--set run.end_time=0.2 --out " + split + " --restart " + split + "/checkpoint");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  // The final fluid field and disc state at full precision (binary float64 VTK). The checkpoint
  // files themselves are not compared byte for byte: dem::ContactHistory has padding bytes after
  // its `int branch` that CheckpointWriter copies raw, so they carry unspecified values.
  for (const char* file : {"vtk/fluid_00002.vti", "vtk/particles_00002.vtp"}) {
    const std::string a = bytes(fs::path(straight) / file), b = bytes(fs::path(split) / file);
    ASSERT_FALSE(a.empty()) << file;
    EXPECT_TRUE(a == b) << "restarted run differs from the uninterrupted one in " << file;
  }
  EXPECT_EQ(bytes(fs::path(straight) / "series" / "particles.csv"),
            bytes(fs::path(split) / "series" / "particles.csv"));
}

}  // namespace
