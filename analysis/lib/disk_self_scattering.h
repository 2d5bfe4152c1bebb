// The self term of I(k) (eq. (scatt)) of the disks of a state: the scattering of the same disks
// at uncorrelated positions, I_self(k) = (1/A) sum_i (2 pi R_i^2 J1(k R_i) / (k R_i))^2.
// I(k) tends to it at k >> 2 pi / a, and at k <~ 2 pi / a it is the part of I that the
// fractal term of eq. (sk-exp) does not describe (the disks' form factor): the shape of the
// fit's background with cd-structure --fit-background self.
#pragma once

#include <vector>

#include "state.h"

namespace cohesive_disk {

// I_self of `state` at each of the wave numbers k (k = 0: (1/A) sum_i (pi R_i^2)^2).
std::vector<double> disk_self_intensity(const State &state, const std::vector<double> &k);

}    // namespace cohesive_disk
