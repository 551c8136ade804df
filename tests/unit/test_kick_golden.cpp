// The planner's output pinned: the Table II kick (and a straight and a left-leg kick) planned
// today must give the same joint trajectory, tick for tick, as the one recorded in
// tests/fixtures/golden/. A refactoring of the planner shows it changed nothing by passing this;
// a change that means to move the plan records the new one on purpose:
//   NAOKICK_WRITE_GOLDEN=1 build/default/bin/kick_plan_tests --gtest_filter='KickGolden.*'
// The tolerance is 1e-12 rad: the same code on the same machine gives the same bits, but a
// reordered sum may move the last bit.

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "golden_fixture.hpp"

namespace naokick::test {
namespace {

constexpr double kToleranceRad = 1e-12;

std::filesystem::path goldenFile(const std::string& name) {
  return std::filesystem::path(NAOKICK_FIXTURES_DIR) / "golden" / (name + ".csv");
}

/// One row per tick: the support (0 both, 1 left, 2 right), then the 25 joints in LoLA order.
std::string toCsv(const GoldenKick& kick) {
  std::ostringstream out;
  out.precision(17);
  out << "# " << kick.header << "\n";
  for (const GoldenRow& row : kick.rows) {
    out << row.support;
    for (const double q : row.q) out << "," << q;
    out << "\n";
  }
  return out.str();
}

std::vector<GoldenRow> readCsv(const std::filesystem::path& file, std::string& header) {
  std::ifstream in(file);
  std::vector<GoldenRow> rows;
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("# ", 0) == 0) {
      header = line.substr(2);
      continue;
    }
    std::istringstream fields(line);
    GoldenRow row;
    std::string cell;
    std::getline(fields, cell, ',');
    row.support = std::stoi(cell);
    for (double& q : row.q) {
      std::getline(fields, cell, ',');
      q = std::stod(cell);
    }
    rows.push_back(row);
  }
  return rows;
}

void expectGolden(const std::string& name, const GoldenKick& now) {
  const std::filesystem::path file = goldenFile(name);
  if (std::getenv("NAOKICK_WRITE_GOLDEN") != nullptr) {
    std::filesystem::create_directories(file.parent_path());
    std::ofstream(file) << toCsv(now);
    GTEST_SKIP() << "wrote " << file;
  }
  ASSERT_TRUE(std::filesystem::exists(file)) << file;
  std::string header;
  const std::vector<GoldenRow> pinned = readCsv(file, header);
  EXPECT_EQ(now.header, header);
  ASSERT_EQ(now.rows.size(), pinned.size()) << "ticks";
  for (std::size_t t = 0; t < pinned.size(); ++t) {
    ASSERT_EQ(now.rows[t].support, pinned[t].support) << "tick " << t;
    for (std::size_t j = 0; j < lola::kJointCount; ++j) {
      ASSERT_NEAR(now.rows[t].q[j], pinned[t].q[j], kToleranceRad)
          << "tick " << t << " " << lola::name(static_cast<lola::Joint>(j));
    }
  }
}

TEST(KickGolden, TableIITrajectoryIsUnchanged) {
  expectGolden("table2", plannedGolden({0.15, -0.05}, {2.0, 0.6}));
}

TEST(KickGolden, StraightRightKickIsUnchanged) {
  expectGolden("straight_right", plannedGolden({0.16, -0.05}, {2.5, -0.05}));
}

TEST(KickGolden, LeftLegKickIsUnchanged) {
  expectGolden("left_leg", plannedGolden({0.15, 0.05}, {2.0, -0.3}));
}

}  // namespace
}  // namespace naokick::test
