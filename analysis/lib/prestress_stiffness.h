// The prestress (geometric) term of the full stiffness matrix (appendix: "a small correction
// to eq. (defstiff) due to the contact forces prior to the load increment"): a pair whose centres
// are l apart and which carries the normal force N (repulsion positive) resists a relative
// displacement of the centres across the line of centres, t . (u_j - u_i), with the stiffness
// -N / l, the transverse second derivative of a pair energy. Compressed pairs soften, pairs in
// tension (adhesive contacts at rest, N ~ -F0, and every distant pair) stiffen. The terms in the
// tangential force T and in the rolling moment are left out.
#pragma once

#include "stiffness_rows.h"

namespace cohesive_disk {

// Stiffness -N/l of a pair with normal force N and centre distance l.
double prestress_stiffness(double normal_force, double centre_distance);

// One row per pair: t . (u_j - u_i) with stiffness -N/l (pairs with N = 0 are skipped).
StiffnessRows prestress_rows(const State &state, long dofs_per_disk);

}    // namespace cohesive_disk
