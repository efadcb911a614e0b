// CSV series and validation.csv (DESIGN §3): round trip, restart trimming, statuses, quoting, NaN.
#include "pfdem/io/table.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "scratch.hpp"

namespace {

using pfdem::io::Status;
using pfdem::test::ScratchDir;

TEST(Table, CsvRoundTripKeepsTenSignificantDigits) {
  ScratchDir dir;
  const auto file = dir / "drag.csv";
  const double nan = std::numeric_limits<double>::quiet_NaN();
  {
    pfdem::io::CsvWriter csv(file, {"t_s", "v_m_s", "note"});
    EXPECT_EQ(csv.columns(), 3u);
    csv.row({0.0, 1.23456789012345, 1.0});
    csv.row({1e-9, -2.5e10, nan});
    csv.row_text({"2", "3", "a, b"});
    EXPECT_THROW(csv.row({1.0}), std::invalid_argument);
  }
  const std::string text = pfdem::test::read_text(file);
  std::printf("file:\n%s", text.c_str());
  EXPECT_EQ(text, "t_s,v_m_s,note\n0,1.23456789,1\n1e-09,-2.5e+10,nan\n2,3,\"a, b\"\n");

  const auto data = pfdem::io::read_csv(file);
  ASSERT_EQ(data.columns, (std::vector<std::string>{"t_s", "v_m_s", "note"}));
  ASSERT_EQ(data.rows.size(), 3u);
  const auto v = data.column("v_m_s");
  std::printf("v_m_s read back: %.12g %.12g %.12g\n", v[0], v[1], v[2]);
  EXPECT_NEAR(v[0], 1.23456789012345, 1e-9 * 1.23456789012345);
  EXPECT_DOUBLE_EQ(v[1], -2.5e10);
  EXPECT_TRUE(std::isnan(data.column("note")[1]));
  EXPECT_TRUE(std::isnan(data.column("note")[2])) << "non-numeric cell reads as NaN";
  EXPECT_THROW(data.column("missing"), std::out_of_range);
}

TEST(Table, CsvAppendOnRestartWritesNoSecondHeader) {
  ScratchDir dir;
  const auto file = dir / "series.csv";
  pfdem::io::CsvWriter(file, {"t_s", "x_m"}).row({0, 1});
  pfdem::io::CsvWriter(file, {"t_s", "x_m"}, true).row({1, 2});
  const auto data = pfdem::io::read_csv(file);
  std::printf("after append: %zu rows\n", data.rows.size());
  EXPECT_EQ(data.rows.size(), 2u);
  EXPECT_EQ(data.column("x_m"), (std::vector<double>{1, 2}));
}

TEST(Table, RestartKeepsTheRowAtTheCheckpointTime) {
  // A die2d_6000 leg ended at t ≈ 0.03820000259…: its snapshot row printed as 0.0382000026,
  // above t, and the restarted leg dropped it from snapshots.csv (plot.py then lost the figure).
  ScratchDir dir;
  const auto file = dir / "snapshots.csv";
  const double t = 0.0382000025957;
  {
    pfdem::io::CsvWriter csv(file, {"t_s", "index"});
    csv.row({0.01, 0});
    csv.row({t, 1});
    csv.row({t + 7.62834e-9, 2});  // the next step: written after the checkpoint
  }
  const double printed = pfdem::io::read_csv(file).column("t_s")[1];
  std::printf("t = %.17g is written as %.17g\n", t, printed);
  EXPECT_GT(printed, t) << "the case this test is about: the written time rounds up";
  pfdem::io::keep_rows_until(file, t);
  EXPECT_EQ(pfdem::io::read_csv(file).column("index"), (std::vector<double>{0, 1}));
}

TEST(Table, ValidationStatusesAndFileFormat) {
  pfdem::io::ValidationTable table;
  EXPECT_EQ(table.check_relative("drag coefficient", 1.02, 1.0, 0.05, "-", "Table 4.1").status,
            Status::pass);
  EXPECT_EQ(table.check_relative("terminal velocity", 0.9, 1.0, 0.05, "m/s", "Fig. 4.10").status,
            Status::fail);
  EXPECT_EQ(table.check_absolute("gap", 1e-4, 0.0, 2e-4, "m", "Table 4.2, Fig. 4.12").status,
            Status::pass);
  EXPECT_EQ(table.check_relative("blown up", std::nan(""), 1.0, 0.05, "m", "x").status,
            Status::fail)
      << "NaN never passes";
  EXPECT_EQ(table.check("monotone", 3, 0, 0, true, "-", "Eq. 2.13").status, Status::pass);
  EXPECT_EQ(table.info("steps", 1200, std::nan(""), "-", "run").status, Status::info);
  EXPECT_TRUE(table.any_failed());
  table.log_summary();

  ScratchDir dir;
  const auto file = dir / "validation.csv";
  table.write(file);
  const std::string text = pfdem::test::read_text(file);
  std::printf("validation.csv:\n%s", text.c_str());
  EXPECT_EQ(text,
            "quantity,value,reference,unit,tolerance,source,status\n"
            "drag coefficient,1.02,1,-,5%,Table 4.1,PASS\n"
            "terminal velocity,0.9,1,m/s,5%,Fig. 4.10,FAIL\n"
            "gap,0.0001,0,m,0.0002,\"Table 4.2, Fig. 4.12\",PASS\n"
            "blown up,nan,1,m,5%,x,FAIL\n"
            "monotone,3,0,-,0,Eq. 2.13,PASS\n"
            "steps,1200,nan,-,nan,run,INFO\n");
  EXPECT_FALSE(std::filesystem::exists(dir / "validation.csv.tmp"));

  const auto data = pfdem::io::read_csv(file);
  EXPECT_EQ(data.columns.size(), 7u);
  EXPECT_DOUBLE_EQ(data.column("value")[2], 1e-4) << "quoted field did not shift the columns";
}

TEST(Table, AllPassingTableHasNoFailure) {
  pfdem::io::ValidationTable table;
  table.check_absolute("x", 1.0, 1.0, 0.0, "m", "exact");
  table.info("y", 2.0, 2.0, "m", "note");
  EXPECT_FALSE(table.any_failed());
  EXPECT_EQ(table.rows().size(), 2u);
}

}  // namespace
