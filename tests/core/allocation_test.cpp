// The step loop performs no heap allocation: a counting global operator new.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "uuvtrack/paper/builtin.h"
#include "uuvtrack/io/scenario_loader.h"
#include "uuvtrack/simulation/simulation.h"

namespace {
std::atomic<long> g_allocations{0};
}

void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace uuvtrack {
namespace {

void expect_no_allocation_in_loop(const Scenario& s, const std::string& controller) {
  Simulation sim(s, *s.find_controller(controller));
  const long before = g_allocations.load();
  long steps = 0;
  while (sim.step()) ++steps;
  const long during = g_allocations.load() - before;
  EXPECT_GT(steps, 1000);
  EXPECT_EQ(during, 0) << controller << ": " << during << " allocations in " << steps << " steps";
}

TEST(Allocation, TheStepLoopDoesNotAllocate) {
  for (int condition : {2, 3})
    for (const char* c : {"fdo-ntsmc", "ntsmc", "bsmc"})
      expect_no_allocation_in_loop(builtin_paper_scenario(condition), c);
}

// The real plant: eight thrusters (allocation with redistribution), a Gauss-Markov current,
// noisy sampled and delayed measurements (scenarios/bluerov2/helix-real-plant.yaml), and an
// actuator delay on top.
TEST(Allocation, TheStepLoopDoesNotAllocateWithTheRealPlant) {
  Scenario s = load_scenario_file(std::string(UUVTRACK_SOURCE_DIR) +
                                  "/scenarios/bluerov2/helix-real-plant.yaml");
  s.simulation.horizon_s = 20;
  s.actuator_delay = 3;
  ASSERT_FALSE(s.vehicle.thrusters.empty());
  ASSERT_FALSE(s.environment.current.is_constant());
  ASSERT_FALSE(s.sensors.is_identity());
  for (const char* c : {"fdo-ntsmc", "ntsmc", "bsmc"}) expect_no_allocation_in_loop(s, c);
}

TEST(Allocation, TheCounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);
}

}  // namespace
}  // namespace uuvtrack
