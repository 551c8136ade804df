// naokick's command line (issue 19, defect 9): numeric options that make no sense (a negative
// count, NaN, a wrong number of numbers) are refused with exit 2 when it is read.

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "naokick/app/command_line.hpp"
#include "naokick/walk/velocity_changes.hpp"

namespace naokick::app {
namespace {

/// parseCommandLine's exit code for `args` (after the program name), or -1 to go on.
int exitCodeOf(std::vector<std::string> args, CommandLine& out) {
  args.insert(args.begin(), "naokick");
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  const auto code = parseCommandLine(static_cast<int>(argv.size()), argv.data(), out);
  return code ? *code : -1;
}

int exitCodeOf(std::vector<std::string> args) {
  CommandLine out;
  return exitCodeOf(std::move(args), out);
}

TEST(CommandLine, SensibleNumbersAreTaken) {
  CommandLine out;
  EXPECT_EQ(exitCodeOf({"--max-frames", "500", "--kick-ball", "0.15,0.05", "--kick-target",
                        "1.0,0.2", "--realtime-priority", "40"},
                       out),
            -1);
  EXPECT_EQ(out.maxFrames, 500U);
  EXPECT_EQ(out.kick.ball, "0.15,0.05");
}

TEST(CommandLine, ANegativeFrameCountIsRefusedNotWrapped) {
  EXPECT_EQ(exitCodeOf({"--max-frames", "-1"}), 2);
  EXPECT_EQ(exitCodeOf({"--max-frames", "nan"}), 2);
}

TEST(CommandLine, KickPositionsThatAreNotFiniteNumbersAreRefusedAtOnce) {
  EXPECT_EQ(exitCodeOf({"--kick-ball", "nan,0.05", "--kick-target", "1,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--kick-ball", "0.15,0.05", "--kick-target", "1,inf"}), 2);
  EXPECT_EQ(exitCodeOf({"--kick-ball", "0.15", "--kick-target", "1,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--kick-ball", "0.15,0.05", "--kick-goal", "1,0.5,1"}), 2);
}

TEST(CommandLine, AWalkTakesThreeNumbersAndExcludesAKickAndTheOtherWalk) {
  CommandLine out;
  EXPECT_EQ(exitCodeOf({"--walk", "0.1,0,0.2", "--for", "4"}, out), -1);
  EXPECT_TRUE(out.walkRequested());
  EXPECT_EQ(out.walkForS, 4.0);
  EXPECT_EQ(exitCodeOf({"--walk-to", "0.5,0.2,45"}), -1);
  EXPECT_EQ(exitCodeOf({"--walk", "0.1,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk", "0.1,nan,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk", "0.1,0,0", "--for", "-1"}), 2);
  EXPECT_EQ(exitCodeOf({"--for", "3"}), 2) << "--for needs --walk";
  EXPECT_EQ(exitCodeOf({"--walk", "0.1,0,0", "--walk-to", "1,0,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk", "0.1,0,0", "--kick-ball", "0.15,0", "--kick-target", "1,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk-to", "1,0,0", "--auto", "--images", "x.png"}), 2);
}

TEST(CommandLine, AWalkThatChangesOnTheWayIsSeededOrWrittenOutAndExcludesTheOthers) {
  CommandLine out;
  EXPECT_EQ(exitCodeOf({"--walk-random", "7", "--for", "600"}, out), -1);
  EXPECT_EQ(out.walkRandomSeed, 7U);
  EXPECT_EQ(out.walkForS, 600.0);
  EXPECT_TRUE(out.steeredWalkRequested());
  EXPECT_EQ(exitCodeOf({"--walk-changes", "0:0.1,0,0;3:0,0.05,0.3", "--for", "8"}), -1);
  EXPECT_EQ(exitCodeOf({"--walk", "0.1,0,0", "--for", "40"}), -1) << "renewed as it goes";
  EXPECT_EQ(exitCodeOf({"--walk-random", "7", "--walk", "0.1,0,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk-random", "7", "--walk-changes", "0:0.1,0,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk-changes", "0:0.1,0,0", "--walk-to", "1,0,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk-random", "7", "--kick-ball", "0.15,0", "--kick-target", "1,0"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk-random", "x"}), 2);
  EXPECT_EQ(exitCodeOf({"--walk-random", "7", "--for", "4000"}), 2);
}

TEST(CommandLine, WrittenOutChangesNameTheItemAtFault) {
  const auto refusal = [](const std::string& text) {
    try {
      (void)walk::parseVelocityChanges(text, "--walk-changes");
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  EXPECT_EQ(walk::parseVelocityChanges("0:0.1,0,0;2.5:0,-0.05,0.3", "--walk-changes").size(), 2U);
  EXPECT_NE(refusal("0:0.1,0,0;2.5").find("'2.5' is not T:vx,vy,ω"), std::string::npos);
  EXPECT_NE(refusal("1:0.1,0,0").find("start at 0"), std::string::npos);
  EXPECT_NE(refusal("0:0.1,0,0;3:0,0,0;2:0,0,0").find("'2:0,0,0'"), std::string::npos);
  EXPECT_NE(refusal("0:0.1,0").find("--walk-changes"), std::string::npos);
  EXPECT_NE(refusal("0:0.1,nan,0").find("--walk-changes"), std::string::npos);
}

TEST(CommandLine, AnApproachNeedsAKickAndMayHaveTheBottomCamera) {
  CommandLine out;
  EXPECT_EQ(exitCodeOf({"--kick-ball", "0.8,0.2", "--kick-target", "3,0.5", "--approach",
                        "--images", "bottom.png"},
                       out),
            -1);
  EXPECT_TRUE(out.approach);
  EXPECT_EQ(out.autoOptions.bottomImages, "bottom.png");
  EXPECT_EQ(exitCodeOf({"--approach"}), 2) << "--approach needs --kick-ball";
  EXPECT_EQ(exitCodeOf({"--kick-ball", "0.8,0.2", "--kick-target", "3,0.5", "--images", "b.png"}),
            2)
      << "the images belong to --auto or --approach";
}

TEST(CommandLine, RealtimeNumbersOutOfRangeAreRefused) {
  EXPECT_EQ(exitCodeOf({"--realtime-priority", "100"}), 2);
  EXPECT_EQ(exitCodeOf({"--cpu", "-2"}), 2);
  EXPECT_EQ(exitCodeOf({"--overrun-budget-us", "0"}), 2);
}

}  // namespace
}  // namespace naokick::app
