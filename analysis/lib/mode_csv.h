// CSV files of cd-elastic: the computed modes, the density of states and the displacement
// fields of the lowest non-zero modes (one row per disk and mode, with its position and radius
// so that a picture needs no other file).
#pragma once

#include <string>

#include "state.h"
#include "vibrational_modes.h"

namespace cohesive_disk {

// mode, omega2, omega (0 for omega2 < 0), participation, zero (1 for a zero mode), negative
void write_modes_csv(const std::string &path, const ModeSpectrum &spectrum);
// omega_lo, omega_hi, omega (bin centre), D
void write_dos_csv(const std::string &path, const DensityOfStates &dos);
// mode, omega, id, x, y, radius, ux, uy, a_dtheta (0 in the frictionless model)
void write_mode_vectors_csv(const std::string &path, const State &state,
                            const ModeSpectrum &spectrum);

}    // namespace cohesive_disk
