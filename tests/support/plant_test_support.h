#pragma once
// Shared by the plant tests: the BlueROV2 Heavy's eight thrusters, written out from the
// published layout, independently of the YAML loader (tests/data/bluerov2_heavy_thrusters.yaml
// holds the same layout and plant_loader_test checks that the two agree).
//
// Source: von Benzon, Sorensen, Uth, Jouffroy, Liniger, Pedersen (2022), "An Open-Source
// Benchmark Simulator: Control of a BlueROV2 Underwater Robot", J. Mar. Sci. Eng. 10(12):1898,
// doi:10.3390/jmse10121898, Table A1: horizontal thrusters at Rz(a_i) [0.156, 0.111, 0.085] m,
// vertical ones at Rz(g_i) [0.120, 0.218, 0] m, the angles placing them at the four mirror
// images; horizontal directions Rz(b_i) [1, -1, 0]/sqrt(2) with b = {0, pi/2, 3pi/2, pi} (the
// table's 3pi/4 for thruster 3 would not point it at 45 deg; 3pi/2 is what makes the frame's
// vectored layout); vertical directions -z (up, in this NED body frame). Limits: Blue
// Robotics' T200 at 16 V, 5.25 kgf forward and 4.1 kgf reverse (51.5 N, -40.2 N).

#include <cmath>
#include <vector>

#include "uuvtrack/actuation/thrusters.h"

namespace uuvtrack::test {

inline std::vector<Thruster> bluerov2_heavy_thrusters() {
  const double c = std::sqrt(0.5);
  struct Row {
    const char* name;
    double x, y, z, dx, dy, dz;
  };
  const Row rows[] = {
      {"h1", 0.156, 0.111, 0.085, c, -c, 0},   {"h2", 0.156, -0.111, 0.085, c, c, 0},
      {"h3", -0.156, 0.111, 0.085, -c, -c, 0}, {"h4", -0.156, -0.111, 0.085, -c, c, 0},
      {"v5", 0.120, 0.218, 0.0, 0, 0, -1},     {"v6", 0.120, -0.218, 0.0, 0, 0, -1},
      {"v7", -0.120, 0.218, 0.0, 0, 0, -1},    {"v8", -0.120, -0.218, 0.0, 0, 0, -1},
  };
  std::vector<Thruster> out;
  for (const Row& r : rows) {
    Thruster t;
    t.name = r.name;
    t.r = Vec3(r.x, r.y, r.z);
    t.direction = Vec3(r.dx, r.dy, r.dz);
    t.f_min = -40.2;
    t.f_max = 51.5;
    out.push_back(t);
  }
  return out;
}

}  // namespace uuvtrack::test
