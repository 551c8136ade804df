// naokick-tool jitter's pure parts: cyclictest's JSON result and its histogram overflow,
// percentiles read from 1 µs bins, fakelola's report histogram, and the stress-ng command line.

#include <gtest/gtest.h>

#include <algorithm>
#include <nlohmann/json.hpp>

#include "naokick/jitter/jitter_cyclictest.hpp"
#include "naokick/jitter/jitter_distribution.hpp"
#include "naokick/jitter/jitter_load.hpp"
#include "naokick/tool/number_list.hpp"

namespace naokick::tool {
namespace {

// The shape cyclictest 2.40 writes with --json (thread 0 only, fields trimmed).
const char* kCyclictestJson = R"({
  "file_version": 1, "num_threads": 1,
  "thread": {"0": {"histogram": {"27": 1, "30": 5, "31": 3, "40": 1},
                   "cycles": 12, "min": 27, "max": 2998, "avg": 269.4, "cpu": 0}}})";

TEST(Cyclictest, HistogramCyclesBeyondTheBinsAreOverflow) {
  const auto d = fromCyclictestJson(nlohmann::json::parse(kCyclictestJson));
  ASSERT_EQ(d.bins.size(), 4U);
  EXPECT_EQ(d.bins.front().lowerUs, 27);
  EXPECT_EQ(d.bins.back().lowerUs, 40);
  EXPECT_EQ(d.overflow, 2U);  // 12 cycles, 10 in the histogram
  EXPECT_EQ(d.count(), 12U);
  EXPECT_DOUBLE_EQ(d.minUs, 27.0);
  EXPECT_DOUBLE_EQ(d.maxUs, 2998.0);
  EXPECT_DOUBLE_EQ(d.meanUs, 269.4);
  EXPECT_DOUBLE_EQ(d.percentile(0.5), 30.0);     // rank 6: the 5th of the five 30s
  EXPECT_DOUBLE_EQ(d.percentile(0.99), 2998.0);  // rank 12 is in the overflow: the max
}

TEST(Cyclictest, NoThreadZeroIsAnError) {
  EXPECT_ANY_THROW(fromCyclictestJson(nlohmann::json::parse(R"({"thread": {}})")));
}

TEST(Cyclictest, CommandLineIsFifoOnTheLoopsCpu) {
  CyclictestOptions o;
  o.priority = 50;
  o.cpu = 1;
  o.durationS = 100;
  o.jsonPath = "/tmp/c.json";
  const auto argv = cyclictestCommand(o);
  const auto has = [&](const std::string& a, const std::string& b) {
    const auto it = std::find(argv.begin(), argv.end(), a);
    return it != argv.end() && it + 1 != argv.end() && *(it + 1) == b;
  };
  EXPECT_EQ(argv.front(), "cyclictest");
  EXPECT_TRUE(has("-p", "50"));
  EXPECT_TRUE(has("-a", "1"));
  EXPECT_TRUE(has("-t", "1"));
  EXPECT_TRUE(has("-i", "1000"));
  EXPECT_TRUE(has("-D", "100"));
  EXPECT_NE(std::find(argv.begin(), argv.end(), "-m"), argv.end());
  EXPECT_EQ(argv.back(), "--json=/tmp/c.json");
}

TEST(Distribution, NearestRankOverBins) {
  LatencyDistribution d;
  d.bins = {{10, 90}, {20, 9}, {500, 1}};
  d.maxUs = 500.7;
  EXPECT_EQ(d.count(), 100U);
  EXPECT_DOUBLE_EQ(d.percentile(0.5), 10.0);
  EXPECT_DOUBLE_EQ(d.percentile(0.99), 20.0);
  EXPECT_DOUBLE_EQ(d.percentile(0.999), 500.0);
  EXPECT_DOUBLE_EQ(LatencyDistribution{}.percentile(0.99), 0.0);
}

TEST(Distribution, FromFakelolaReportHistogram) {
  const auto d = fromFakelolaHistogram(
      nlohmann::json::parse(R"({"bin_us": 1, "bins": [[75, 3], [62, 1], [7000, 1]]})"));
  ASSERT_EQ(d.bins.size(), 3U);
  EXPECT_EQ(d.bins.front().lowerUs, 62);  // sorted
  EXPECT_DOUBLE_EQ(d.minUs, 62.0);
  EXPECT_DOUBLE_EQ(d.maxUs, 7000.0);
  EXPECT_DOUBLE_EQ(d.meanUs, (62.5 + 3 * 75.5 + 7000.5) / 5.0);
  EXPECT_ANY_THROW(fromFakelolaHistogram(nlohmann::json::parse(R"({"bin_us": 10, "bins": []})")));
}

TEST(Load, NamesAndStressCommands) {
  EXPECT_EQ(parseLoad("none"), Load::None);
  EXPECT_EQ(parseLoad("other-core"), Load::OtherCore);
  EXPECT_EQ(parseLoad("all"), Load::All);
  EXPECT_THROW(parseLoad("some"), UsageError);
  EXPECT_TRUE(stressCommand(Load::None, 0, {0, 1}, 60).empty());
  const auto other = stressCommand(Load::OtherCore, 0, {0, 1}, 60);
  ASSERT_FALSE(other.empty());
  EXPECT_EQ(other.front(), "stress-ng");
  const auto taskset = std::find(other.begin(), other.end(), "--taskset");
  ASSERT_NE(taskset, other.end());
  EXPECT_EQ(*(taskset + 1), "1");  // everything but the loop's CPU
  const auto all = stressCommand(Load::All, 0, {0, 1}, 60);
  EXPECT_EQ(*(std::find(all.begin(), all.end(), "--taskset") + 1), "0,1");
  EXPECT_EQ(*(std::find(all.begin(), all.end(), "--cpu") + 1), "2");
  EXPECT_THROW(stressCommand(Load::OtherCore, 0, {0}, 60), UsageError);
}

}  // namespace
}  // namespace naokick::tool
