// Progress lines give the rate of the interval since the last line (a run that slows down shows
// its present rate and an ETA from it), and the final line the whole run's.
#include "pfdem/core/progress.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include "pfdem/core/log.hpp"

namespace {

// The "N steps/s" of each progress line in a log file.
std::vector<double> rates(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::vector<double> out;
  const std::regex rate(R"(([0-9.e+]+) steps/s)");
  std::string line;
  std::smatch m;
  while (std::getline(in, line))
    if (std::regex_search(line, m, rate)) out.push_back(std::stod(m[1]));
  return out;
}

TEST(Progress, RunningLineGivesTheLastIntervalsRate) {
  if (pfdem::log::stderr_is_terminal()) GTEST_SKIP() << "on a terminal the running lines are not logged";
  const auto file = std::filesystem::temp_directory_path() / "pfdem_progress_test.log";
  std::filesystem::remove(file);
  pfdem::log::open_file(file);
  {
    pfdem::Progress progress("run", 1.0, 0.0);  // a line at each look at the clock (interval 0 s)
    progress.update(1, 0.0);                      // the start
    progress.update(1000000, 0.1);                // fast: a line, ~10^6 steps at once
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    progress.update(1000256, 0.2);                // slow: a line, 256 steps in ≥ 50 ms
    progress.finish(1000256, 0.2);
  }
  pfdem::log::close_file();
  const std::vector<double> r = rates(file);
  ASSERT_EQ(r.size(), 3u);
  // Second line: 256 steps in ≥ 50 ms, not the run's average of 10^6 steps in that time.
  EXPECT_LT(r[1], 256 / 0.05 * 1.01);
  // Final line: the whole run's average.
  EXPECT_GT(r[2], 1e6);
}

}  // namespace
