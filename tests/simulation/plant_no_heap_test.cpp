// The plant blocks' steps perform no heap allocation once built: a counting global operator
// new, as in allocation_test.cpp (skipped under the sanitizers, which replace it themselves).

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>

#include "support/plant_test_support.h"
#include "uuvtrack/environment/ocean_current.h"
#include "uuvtrack/actuation/actuator_delay.h"
#include "uuvtrack/sensing/sensors.h"
#include "uuvtrack/actuation/actuator_delay.h"
#include "uuvtrack/actuation/thrust_allocation.h"
#include "uuvtrack/actuation/thruster_dynamics.h"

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

TEST(PlantNoHeap, StepsDoNotAllocate) {
  std::vector<Thruster> thrusters = test::bluerov2_heavy_thrusters();
  for (Thruster& t : thrusters) {
    t.time_constant = 0.05;
    t.rate_limit = 500;
  }
  const ThrustAllocator allocator(thrusters);
  ThrusterDynamics dynamics(thrusters);
  OceanCurrentParams cp;
  cp.speed = {0.3, 0.02, 0.1, 0.0, 1.0};
  cp.beta = {0.5, 0.05, 0.1, -10, 10};
  cp.alpha = {0.0, 0.01, 0.1, -0.2, 0.2};
  OceanCurrent current(cp, 1, 0);
  SensorParams sp;
  sp.pose.sigma = Vec6::Constant(0.01);
  sp.pose.sample_every = 10;
  sp.pose.delay = 5;
  sp.velocity.sigma = Vec6::Constant(0.01);
  sp.velocity.delay = 3;
  Sensors sensors(sp, 1, 0);
  ActuatorDelay delay(5);

  Vec6 eta = (Vec6() << 1, 2, 3, 0.1, 0.2, 0.3).finished();
  const Vec6 nu = (Vec6() << 0.5, 0.1, 0.0, 0.01, 0.02, 0.03).finished();
  double checksum = 0;
  const long before = g_allocations.load();
  for (int k = 0; k < 2000; ++k) {
    const double s = (k % 7) * 60.0;  // every seventh command saturates, others not
    const Vec6 tau = (Vec6() << s + 10, -5, 8, 0.5, 0.2, 0.1 * s + 1).finished();
    const AllocationResult a = allocator.allocate(delay.push(tau));
    const AllocationResult c = allocator.allocate_clamped(tau);
    const ThrustVector& f = dynamics.step(a.f, 1e-3);
    current.step(1e-3);
    const Vec6 nu_r = current.relative_velocity(nu, eta);
    eta[kX] += 1e-3;
    const Vec6 y = sensors.measure_pose(eta) + sensors.measure_velocity(nu_r);
    checksum += f.sum() + c.f.sum() + y.sum() + a.passes;
  }
  const long during = g_allocations.load() - before;
  EXPECT_EQ(during, 0) << during << " allocations";
  EXPECT_TRUE(std::isfinite(checksum));
}

TEST(PlantNoHeap, TheCounterSeesAllocations) {
  const long before = g_allocations.load();
  auto* p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);
}

}  // namespace
}  // namespace uuvtrack
