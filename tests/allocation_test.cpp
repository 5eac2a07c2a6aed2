// The step loop performs no heap allocation: a counting global operator new.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "uuvtrack/builtin.h"
#include "uuvtrack/simulation.h"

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

TEST(Allocation, TheCounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);
}

}  // namespace
}  // namespace uuvtrack
