// What a model's own pendulum mode can put into the payload-stage remainder of a run: the
// model's replayed swing of either channel and its rate (any amplitude, phase and small delay),
// a constant and a drift. The tests for a mode the model lacks take this part out first.
#pragma once

#include <Eigen/Dense>  // IWYU pragma: keep
#include <cstddef>

#include "swingfree/diagnose/diagnosis_run.hpp"

namespace swingfree::detail {

// Columns over samples [first, first + m): the replayed swing of both channels and their rates,
// then a constant and a drift; with `drifting`, also the swings and rates times time (amplitude
// and phase that drift over a whole run, as a cable length a little off gives).
Eigen::MatrixXd own_mode_basis(const RunSignals& replay, double sample_hz, std::size_t first,
                               std::size_t m, bool drifting);

}  // namespace swingfree::detail
