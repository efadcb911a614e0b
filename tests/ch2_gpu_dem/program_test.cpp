// The program contract of ch2_gpu_dem (DESIGN §3): bad input exits 2 with a message naming the
// key, an existing run folder is never overwritten, and a run stopped at step k and restarted
// from its checkpoint ends bit-identical to the uninterrupted run.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "../support/program_runner.hpp"

namespace {

namespace fs = std::filesystem;

using Result = pfdem::testing::ProgramResult;

// Runs the chapter program (in the background of a shell running `background_then`, if given).
Result run(const std::string& args, const std::string& background_then = "") {
  return pfdem::testing::run_program(CH2_EXECUTABLE, args, background_then);
}
std::string scratch(const std::string& name) { return pfdem::testing::scratch_folder(CH2_SCRATCH, name); }
std::string bytes(const fs::path& file) { return pfdem::testing::file_bytes(file); }

// The moments of the rows of a run's series/speedup.csv.
std::vector<double> speedup_moments(const std::string& out) {
  std::istringstream csv(bytes(fs::path(out) / "series" / "speedup.csv"));
  std::string line;
  std::vector<double> moments;
  std::getline(csv, line);  // header
  while (std::getline(csv, line)) moments.push_back(std::stod(line.substr(0, line.find(','))));
  return moments;
}

// A very short run of the 2D quick case (a few hundred steps).
const char* kShort = "--case die2d_6000 --quick --set speedup.moments=[] --set run.snapshots=[] ";

TEST(Ch2Program, ListsCases) {
  const Result r = run("--list");
  EXPECT_EQ(r.code, 0);
  for (const char* c : {"die2d_6000", "die2d_60000", "die3d_20000"}) EXPECT_NE(r.output.find(c), std::string::npos);
}

TEST(Ch2Program, BadInputExitsTwoNamingTheKey) {
  struct Bad {
    std::string args, key;
  } cases[] = {
      {"--set dem.safety=2.0", "dem.safety"},                    // out of range
      {"--set dem.safety=\\\"fast\\\"", "dem.safety"},           // wrong type
      {"--set dem.saftey=0.1", "dem.saftey"},                    // unknown key (typo)
      {"--set dem.safety", "--set"},                             // not key=value
      {"--set dem.contact=\\\"hooke\\\"", "dem.contact"},        // not a choice
      {"--set dem.rebuild_distance=1e-3", "dem.rebuild_distance"},  // XRES > TOL
      {"--sim warp", "--sim"},
  };
  for (const auto& c : cases) {
    const std::string out = scratch("bad");
    const Result r = run(std::string(kShort) + c.args + " --out " + out);
    std::printf("%-40s -> exit %d: %s", c.args.c_str(), r.code, r.output.substr(r.output.rfind("[error]")).c_str());
    EXPECT_EQ(r.code, 2) << c.args;
    EXPECT_NE(r.output.find(c.key), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(fs::path(out) / "case.toml")) << "bad input must not start a run";
  }
  EXPECT_EQ(run("--case no_such_case").code, 2);
}

TEST(Ch2Program, RefusesToOverwriteAnotherRun) {
  const std::string out = scratch("existing");
  ASSERT_EQ(run(std::string(kShort) + "--set run.end_time=0.0002 --out " + out).code, 0);
  const std::string before = bytes(fs::path(out) / "series" / "die_fill.csv");
  const Result again = run(std::string(kShort) + "--set run.end_time=0.0004 --out " + out);
  EXPECT_EQ(again.code, 2);
  EXPECT_NE(again.output.find("--out"), std::string::npos);
  EXPECT_EQ(bytes(fs::path(out) / "series" / "die_fill.csv"), before);
}

TEST(Ch2Program, RestartIsBitIdentical) {
  const std::string straight = scratch("straight"), split = scratch("split");
  ASSERT_EQ(run(std::string(kShort) + "--set run.end_time=0.0006 --out " + straight).code, 0);
  ASSERT_EQ(run(std::string(kShort) + "--set run.end_time=0.0003 --out " + split).code, 0);
  const Result resumed = run(std::string(kShort) + "--set run.end_time=0.0006 --out " + split +
                             " --restart " + split + "/checkpoint");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  const std::string a = bytes(fs::path(straight) / "checkpoint" / "latest.chk");
  const std::string b = bytes(fs::path(split) / "checkpoint" / "latest.chk");
  ASSERT_FALSE(a.empty());
  EXPECT_TRUE(a == b) << "restarted run differs from the uninterrupted one";
  EXPECT_EQ(bytes(fs::path(straight) / "series" / "die_fill.csv"),
            bytes(fs::path(split) / "series" / "die_fill.csv"));
}

// The speed-up rows measured before a restart stay in series/speedup.csv after it.
TEST(Ch2Program, RestartKeepsEarlierSpeedupRows) {
  const std::string out = scratch("speedup_split");
  const std::string args = "--case die2d_6000 --quick --set run.snapshots=[] --set speedup.steps=5 --out " + out;
  ASSERT_EQ(run(args + " --set speedup.moments=[0.0002] --set run.end_time=0.0003").code, 0);
  const Result resumed = run(args + " --set speedup.moments=[0.0002,0.0005] --set run.end_time=0.0006 "
                             "--restart " + out + "/checkpoint");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  const std::vector<double> moments = speedup_moments(out);
  ASSERT_EQ(moments.size(), 2u) << bytes(fs::path(out) / "series" / "speedup.csv");
  EXPECT_NEAR(moments[0], 0.0002, 1e-6);  // the row of the first part (the step ends past it)
  EXPECT_NEAR(moments[1], 0.0005, 1e-6);
}

// A restart with other moments than the first run's (here a new list after its end) times those
// still to come; the first run's rows stay.
TEST(Ch2Program, RestartWithNewMomentsTimesThem) {
  const std::string out = scratch("speedup_new_moments");
  const std::string args = "--case die2d_6000 --quick --set run.snapshots=[] --set speedup.steps=5 --out " + out;
  ASSERT_EQ(run(args + " --set speedup.moments=[0.0001,0.0002] --set run.end_time=0.0003").code, 0);
  const Result resumed = run(args + " --set speedup.moments=[0.0004] --set run.end_time=0.0005 "
                             "--restart " + out + "/checkpoint");
  ASSERT_EQ(resumed.code, 0) << resumed.output;
  const std::vector<double> moments = speedup_moments(out);
  ASSERT_EQ(moments.size(), 3u) << bytes(fs::path(out) / "series" / "speedup.csv");
  EXPECT_NEAR(moments[2], 0.0004, 1e-6);
}

TEST(Ch2Program, InterruptWritesCheckpointAndRestartFinishes) {
  const std::string out = scratch("interrupted");
  const std::string args = std::string(kShort) + "--out " + out;  // the whole quick run: minutes
  // SIGINT after 1.5 s: the run must stop with exit 1, leaving a checkpoint to continue from.
  const Result stopped = run(args, "& pid=$!; sleep 1.5; kill -INT $pid; wait $pid; exit $?");
  std::printf("interrupted run: exit %d\n", stopped.code);
  EXPECT_EQ(stopped.code, 1) << stopped.output;
  EXPECT_NE(stopped.output.find("--restart"), std::string::npos) << stopped.output;
  ASSERT_TRUE(fs::exists(fs::path(out) / "checkpoint" / "latest.chk"));
  // Continue from the checkpoint to an end time already passed: loads, validates, exits 0.
  const Result resumed = run(args + " --set run.end_time=1e-9 --restart " + out + "/checkpoint");
  EXPECT_EQ(resumed.code, 0) << resumed.output;
}

}  // namespace
