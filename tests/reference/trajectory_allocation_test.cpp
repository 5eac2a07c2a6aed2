// Trajectory::at(t) performs no heap allocation (it runs at every plant step): a counting
// global operator new, as in allocation_test.cpp. Skipped under AddressSanitizer, which
// replaces operator new itself.

#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <memory>
#include <new>

#include "uuvtrack/io/trajectory_loader.h"

#if defined(__SANITIZE_ADDRESS__)
#define UUVTRACK_COUNT_ALLOCATIONS 0
#else
#define UUVTRACK_COUNT_ALLOCATIONS 1
#endif

namespace {
std::atomic<long> g_allocations{0};
}

#if UUVTRACK_COUNT_ALLOCATIONS
// GCC 12 misreads malloc/free inside a replaced operator new/delete as a mismatch.
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmismatched-new-delete"
void* operator new(std::size_t size) {
  ++g_allocations;
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
#pragma GCC diagnostic pop
#endif

namespace uuvtrack {
namespace {

TEST(TrajectoryAllocation, AtDoesNotAllocate) {
  if (!UUVTRACK_COUNT_ALLOCATIONS) GTEST_SKIP() << "operator new belongs to the sanitizer";
  const FileReader csv = [](const std::filesystem::path&) -> std::optional<std::string> {
    return std::string("t,x,psi\n0,0,0\n5,2,1\n9,3,4\n20,1,2\n");
  };
  const char* const sections[] = {
      "circle: {center: [0, 0, 5], radius: 2, period: 40, ramp: 5}",
      "helix: {center: [0, 0, 5], radius: 2, period: 40, vertical_speed: 0.1, heading: 0.3}",
      "lemniscate: {center: [0, 0, 5], size: 8, speed: 0.5, ramp: 5}",
      "waypoints: {points: [{t: 0, pose: [0, 0, 0, 0, 0]}, {t: 4, pose: [1, 2, 3, 0, 1]}, "
      "{t: 9, pose: [0, 0, 0, 0, 0]}]}",
      "waypoints: {interpolation: natural-cubic, points: [{t: 0, pose: [0, 0, 0, 0, 0]}, "
      "{t: 4, pose: [1, 2, 3, 0, 1]}, {t: 9, pose: [0, 0, 0, 0, 0]}]}",
      "csv: {file: a.csv}",
  };
  for (const char* section : sections) {
    const std::shared_ptr<const Trajectory> r = load_trajectory_text(section, "s.yaml", ".", csv);
    ASSERT_NE(r, nullptr);
    double sum = 0;
    const long before = g_allocations.load();
    for (double t = 0; t < 30; t += 1e-3) sum += r->at(t).eta_d_ddot.sum();
    EXPECT_EQ(g_allocations.load() - before, 0) << section;
    EXPECT_TRUE(std::isfinite(sum));
  }
}

TEST(TrajectoryAllocation, TheCounterSeesAllocations) {
  if (!UUVTRACK_COUNT_ALLOCATIONS) GTEST_SKIP() << "operator new belongs to the sanitizer";
  const long before = g_allocations.load();
  auto* p = new std::vector<double>(100);
  delete p;
  EXPECT_GE(g_allocations.load() - before, 2);
}

}  // namespace
}  // namespace uuvtrack
