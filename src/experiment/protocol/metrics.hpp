// Trial metrics (paper Sec. IV-E) from the recorded MPC steps.
#pragma once

#include <vector>

#include "experiment/protocol/trial.hpp"

namespace limbmpc::experiment {

// Coefficient of determination of a least-squares line y ~ a + b t.
// NaN when y does not vary (a line fits trivially; nothing to judge).
double linear_fit_r2(const std::vector<double>& t, const std::vector<double>& y);

// Slip, contact shift and peak force come from trial.physics (every physics
// step) when the trial's monitor filled it, from the records otherwise.
// Fills every metric but those the runner knows first hand (reached_goal,
// times, failure, platform contact, trunk, step counts), then decides success.
// A failure the runner set stays; otherwise the first unmet criterion is
// named: a NaN slip, slip above metrics.max_slip (compared in metres), the
// goal or the start reached at or after the allowed time.
void compute_metrics(const Config& config, TrialResult& trial);

}  // namespace limbmpc::experiment
