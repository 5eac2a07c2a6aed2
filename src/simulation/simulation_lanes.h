#pragma once
/// Several runs stepped together, their plants' RK4 steps four at a time in the lanes of one
/// vector (plant_lanes.h), for a study's runs: each run gives exactly the bits it gives alone.

#include <vector>

#include "simulation/simulation_loop.h"

namespace uuvtrack {

/// Runs every simulation to its end (or to divergence). Those whose plant steps can go in
/// lanes (SimulationLoop::plant_steps_in_lanes) go in groups of up to kRunLanes of the same plant
/// step, in the order given; the others run alone. A run that ends early leaves its lane to a
/// copy of another's inputs until its group ends.
void run_in_lanes(const std::vector<SimulationLoop*>& runs);

}  // namespace uuvtrack
