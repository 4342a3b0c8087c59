// The batch runner: thread-count independence bit for bit, failures kept to their own
// scenario, reuse of a worker's scene without carrying history, no allocation per step.
#include "robodyn/batch/batch.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <numbers>

#include "allocation_counter.h"
#include "models_dir.h"

namespace robodyn::batch {
namespace {

std::string atlas() { return std::string(ROBODYN_MODELS_DIR) + "/atlas/atlas.urdf"; }

// A push sweep: forces × equally spaced horizontal directions, short enough for CI (the
// push lands at 0.1 s and the run ends 0.3 s later, while the robot is still reacting).
std::vector<Scenario> sweep(int forces, int directions, double duration = 0.4) {
  std::vector<Scenario> out;
  for (int f = 0; f < forces; ++f)
    for (int d = 0; d < directions; ++d) {
      Scenario s;
      s.urdf = atlas();
      s.duration = duration;
      const double angle = 2 * std::numbers::pi * d / directions;
      // Up to 1600 N: the QP controller stands through every push of 550 N or less.
      const double force = 100.0 + 500.0 * f;
      s.push.force = {force * std::cos(angle), force * std::sin(angle), 0.0};
      s.push.start = 0.1;
      s.push.duration = 0.1;
      out.push_back(s);
    }
  return out;
}

bool same_bits(double a, double b) { return std::bit_cast<std::uint64_t>(a) == std::bit_cast<std::uint64_t>(b); }

// Every field but wall_time, bit for bit.
void expect_identical(const ScenarioResult& a, const ScenarioResult& b, int i) {
  EXPECT_EQ(a.status, b.status) << "scenario " << i;
  EXPECT_EQ(a.message, b.message) << "scenario " << i;
  EXPECT_EQ(a.standing, b.standing) << "scenario " << i;
  EXPECT_TRUE(same_bits(a.max_foot_slip, b.max_foot_slip)) << "scenario " << i;
  EXPECT_TRUE(same_bits(a.com_excursion, b.com_excursion)) << "scenario " << i;
  EXPECT_TRUE(same_bits(a.com_height_min, b.com_height_min)) << "scenario " << i;
  EXPECT_TRUE(same_bits(a.final_time, b.final_time)) << "scenario " << i;
  EXPECT_EQ(a.steps, b.steps) << "scenario " << i;
}

TEST(BatchRunner, OneTwoAndFourThreadsGiveIdenticalResults) {
  const std::vector<Scenario> scenarios = sweep(4, 4);
  const auto one = run_batch(scenarios, {.workers = 1});
  ASSERT_EQ(one.size(), 16u);
  int standing = 0;
  for (const ScenarioResult& r : one) standing += r.standing;
  // Pushes that are recovered from and pushes that are not: the comparison covers both.
  EXPECT_GT(standing, 0);
  EXPECT_LT(standing, 16);
  // Different pushes give different runs: identical results would not be a sign of anything.
  EXPECT_FALSE(same_bits(one[0].com_excursion, one[5].com_excursion));
  for (int threads : {2, 4}) {
    const auto many = run_batch(scenarios, {.workers = threads});
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i) expect_identical(one[i], many[i], static_cast<int>(i));
  }
}

TEST(BatchRunner, AReusedWorkerGivesWhatAFreshOneGives) {
  // The run before leaves the controller mid-fall: its solver's warm start, held torque and
  // fallback counters are all far from a fresh controller's.
  std::vector<Scenario> scenarios = sweep(4, 4);
  ScenarioRunner reused;
  for (int previous : {10, 14, 15}) {
    reused.run(scenarios[previous]);
    for (int i : {0, 5}) {
      ScenarioRunner fresh;
      expect_identical(fresh.run(scenarios[i]), reused.run(scenarios[i]), i);
    }
  }
  EXPECT_EQ(reused.rigs_built(), 1);  // one model, contact and controller: built once
}

TEST(BatchRunner, FailingScenariosAreReportedAndTheOthersComplete) {
  std::vector<Scenario> scenarios = sweep(1, 4, 0.3);
  scenarios[1].urdf = "no/such/robot.urdf";
  // A 20 ms RK4 step on the 500 kN/m^1.5 foot contact is far outside its stability region.
  scenarios[2].controller.name = "pd-hold";
  scenarios[2].dt = 0.02;
  scenarios[2].controller.rate = 50;
  scenarios[3].integrator = "euler";
  const auto results = run_batch(scenarios, {.workers = 2});
  EXPECT_TRUE(results[0].ok()) << results[0].message;
  EXPECT_EQ(results[1].status, "error");
  EXPECT_NE(results[1].message.find("scenario 1: "), std::string::npos) << results[1].message;
  EXPECT_NE(results[1].message.find("no/such/robot.urdf"), std::string::npos) << results[1].message;
  EXPECT_EQ(results[2].status, "diverged") << results[2].message;
  EXPECT_FALSE(results[2].standing);
  EXPECT_EQ(results[3].status, "error");
  EXPECT_NE(results[3].message.find("euler"), std::string::npos) << results[3].message;
  // The good scenario is unaffected by its failing neighbours.
  ScenarioRunner alone;
  expect_identical(alone.run(scenarios[0]), results[0], 0);
}

TEST(BatchRunner, NoAllocationPerStep) {
  Scenario s = sweep(1, 1).front();
  ScenarioRunner runner;
  runner.run(s);  // builds the scene and controller, and the solver's first-solve buffers
  auto allocations_for = [&](double duration) {
    s.duration = duration;
    testing::AllocationCounter counter;
    const ScenarioResult r = runner.run(s);
    const std::size_t n = counter.count();
    EXPECT_TRUE(r.ok()) << r.message;
    return std::pair(n, r.steps);
  };
  const auto [short_allocations, short_steps] = allocations_for(0.2);
  const auto [long_allocations, long_steps] = allocations_for(0.4);
  // A run's set-up allocates a fixed amount; twice the steps must not add a single one.
  EXPECT_GT(long_steps, short_steps + 100);
  EXPECT_EQ(long_allocations, short_allocations);
}

TEST(BatchRunner, ProgressIsReportedAndCanCancel) {
  const std::vector<Scenario> scenarios = sweep(1, 6, 0.2);
  int last = 0;
  const auto results = run_batch(scenarios, {.workers = 1, .on_progress = [&](int done, int total) {
                                               EXPECT_EQ(total, 6);
                                               EXPECT_GT(done, last);
                                               last = done;
                                               return done < 2;
                                             }});
  // The worker may have started one more scenario while the callback ran.
  EXPECT_TRUE(last == 2 || last == 3) << last;
  int cancelled = 0;
  for (const ScenarioResult& r : results) cancelled += r.status == "cancelled";
  EXPECT_EQ(cancelled, 6 - last);
  EXPECT_THROW(run_batch(scenarios, {.workers = -1}), Error);
}

}  // namespace
}  // namespace robodyn::batch
