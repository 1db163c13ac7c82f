// SPDX-License-Identifier: MIT
#pragma once

// Request delay, report eq. 1, D22-D23. Times in s.

#include "models/params.hpp"
#include "models/queue.hpp"

namespace davn::models {

// D22: (d/c + request_bits/C) + sojourn + (d/c + response_bits/C).
double request_delay_s(double d_m, double rate_bps, double request_bits, double sojourn_s,
                       double response_bits, double speed_of_light_mps) noexcept;

struct VehicleDelay {
    double w1_s = 0;   // safety request
    double w2_s = 0;   // state request
    double mean_s = 0; // arrival-weighted (lambda1 W1 + lambda2 W2) / (lambda1 + lambda2)
    double miss = 0;   // arrival-weighted share of the two classes over the deadline
};

// D22-D23 for one served vehicle at 3-D distance d_m with rate C from its UAV.
VehicleDelay vehicle_delay(double d_m, double rate_bps, const Sojourn& s, const Params& p) noexcept;

} // namespace davn::models
