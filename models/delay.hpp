// SPDX-License-Identifier: MIT
#pragma once

// Request delay, report eq. 1, D22-D23, defined once for one link (double)
// and for the step kernel's blocks (see models/channel.hpp). Times in s.

#include "models/channel.hpp"

namespace davn::models {

// D22: one-way propagation time d / c of a link of 3-D length d.
template <class T> T propagation_s(const T& d_m, const ChannelConstants& k) { return d_m * k.inv_c; }

// D22: W = (d/c + request transmission) + sojourn + (d/c + response transmission).
template <class T>
T request_delay_s(const T& propagation_s, const T& request_tx_s, const T& sojourn_s, const T& response_tx_s) {
    return ((propagation_s + request_tx_s) + sojourn_s) + (propagation_s + response_tx_s);
}

// D23: the arrival-weighted mean (l1 W1 + l2 W2) / (l1 + l2) of the two
// classes' delays. A class without arrivals has no weight (keeps 0 * inf
// out of the mean).
template <class T> T arrival_weighted_mean(const T& w1_s, const T& w2_s, double l1_hz, double l2_hz) {
    if (l1_hz > 0.0 && l2_hz > 0.0) {
        return (l1_hz * w1_s + l2_hz * w2_s) / (l1_hz + l2_hz);
    }
    if (l1_hz > 0.0) {
        return (l1_hz * w1_s) / (l1_hz + l2_hz);
    }
    return (l2_hz * w2_s) / (l1_hz + l2_hz);
}

// D23: the arrival-weighted share of the two classes' requests over the
// deadline T.
template <class T> T deadline_miss_share(const T& w1_s, const T& w2_s, double l1_hz, double l2_hz, double deadline_s) {
    return (l1_hz * Ops<T>::above(w1_s, deadline_s) + l2_hz * Ops<T>::above(w2_s, deadline_s)) / (l1_hz + l2_hz);
}

} // namespace davn::models
