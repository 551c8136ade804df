// The real-time set-up's steps report what the system actually did: each claim is checked
// against the thread's policy and affinity as the kernel reports them.
#include <gtest/gtest.h>
#include <pthread.h>
#include <sched.h>
#include <unistd.h>

#include <thread>

#include "naokick/app/realtime_setup.hpp"

namespace naokick::app {
namespace {

const RealtimeStep& step(const std::vector<RealtimeStep>& steps, const std::string& name) {
  for (const RealtimeStep& s : steps) {
    if (s.name == name) return s;
  }
  throw std::runtime_error("no step " + name);
}

int policyOfThisThread() {
  int policy = -1;
  sched_param p{};
  pthread_getschedparam(pthread_self(), &policy, &p);
  return policy;
}

// Each test runs its set-up in a thread of its own, so the test runner is never left SCHED_FIFO.
template <class F>
void inThread(F f) {
  std::thread(f).join();
}

TEST(RealtimeSetup, MotionPriorityIsFifoWhenAllowedAndSaysSoWhenRefused) {
  inThread([] {
    RealtimeConfig c;
    c.lockMemory = false;
    c.motionPriority = 10;
    const auto steps = setUpMotionThread(c);
    const RealtimeStep& s = step(steps, "motion_priority");
    if (s.ok) {
      EXPECT_EQ(policyOfThisThread(), SCHED_FIFO);
      EXPECT_EQ(s.detail, "SCHED_FIFO 10");
    } else {  // no privileges: it names what to change, and the thread stays SCHED_OTHER
      EXPECT_EQ(policyOfThisThread(), SCHED_OTHER);
      EXPECT_NE(s.detail.find("refused"), std::string::npos) << s.detail;
      EXPECT_NE(s.detail.find("LimitRTPRIO"), std::string::npos) << s.detail;
    }
    EXPECT_TRUE(step(steps, "prefault_stack").ok);
    EXPECT_EQ(step(steps, "lock_memory").detail, "off (config)");
  });
}

TEST(RealtimeSetup, PriorityZeroMeansSchedOther) {
  inThread([] {
    RealtimeConfig c;
    c.lockMemory = false;
    c.motionPriority = 0;
    const auto steps = setUpMotionThread(c);
    EXPECT_TRUE(step(steps, "motion_priority").ok);
    EXPECT_EQ(policyOfThisThread(), SCHED_OTHER);
  });
}

TEST(RealtimeSetup, PinningToACpuThatDoesNotExistIsAWarningNotAFailure) {
  inThread([] {
    RealtimeConfig c;
    c.lockMemory = false;
    c.motionPriority = 0;
    c.motionCpu = 1000;
    const RealtimeStep s = step(setUpMotionThread(c), "motion_cpu");
    EXPECT_FALSE(s.ok);
    EXPECT_NE(s.detail.find("CPU 1000 refused"), std::string::npos) << s.detail;
  });
}

TEST(RealtimeSetup, MotionPinnedToOneCpuAndVisionOnTheOthers) {
  if (sysconf(_SC_NPROCESSORS_ONLN) < 2) GTEST_SKIP() << "needs two CPUs";
  RealtimeConfig c;
  c.lockMemory = false;
  c.motionPriority = 0;
  c.visionPriority = 0;
  c.motionCpu = 0;
  inThread([&] {
    ASSERT_TRUE(step(setUpMotionThread(c), "motion_cpu").ok);
    cpu_set_t set;
    pthread_getaffinity_np(pthread_self(), sizeof(set), &set);
    EXPECT_EQ(CPU_COUNT(&set), 1);
    EXPECT_TRUE(CPU_ISSET(0, &set));
  });
  inThread([&] {
    ASSERT_TRUE(step(setUpVisionThread(c), "vision_cpus").ok);
    cpu_set_t set;
    pthread_getaffinity_np(pthread_self(), sizeof(set), &set);
    EXPECT_FALSE(CPU_ISSET(0, &set));
    EXPECT_GE(CPU_COUNT(&set), 1);
  });
}

TEST(RealtimeSetup, StepsAreReportedAsJson) {
  const nlohmann::json j = stepsJson({{"lock_memory", false, "mlockall refused"}});
  ASSERT_EQ(j.size(), 1U);
  EXPECT_EQ(j[0]["step"], "lock_memory");
  EXPECT_EQ(j[0]["ok"], false);
  EXPECT_EQ(j[0]["detail"], "mlockall refused");
}

}  // namespace
}  // namespace naokick::app
