// Rank 0 logs the whole job: an iteration's statistics summed / averaged over every
// rank with one all-reduce (torch-free).
#pragma once

#include "engine/learn/algorithm.h"

namespace grove::learn {

class Communicator;

// In place: steps_this_iteration and episodes_finished become sums over ranks; episode
// means are weighted by each rank's finished episodes, per-step means (step reward,
// components, expert reward, assist, diverged fraction) by its steps; collect / update
// seconds become the slowest rank's. Throws DistributedError when the ranks report
// different reward components (they run different tasks or programs).
void reduce_iteration_stats(IterationStats& stats, Communicator& comm);

}  // namespace grove::learn
