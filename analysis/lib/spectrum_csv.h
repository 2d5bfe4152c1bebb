// CSV files of cd-structure: I(k) (written, and read back for --fit-input) and hole radii.
#pragma once

#include <string>
#include <vector>

#include "holes.h"
#include "scattering_function.h"

namespace cohesive_disk {

// Columns k, I and optionally I_err, I_err_modes (the weights of the fit when present) and
// I_self (the disks' self term, the background shape of --fit-background self),
// found by name in the header line.
ScatteringCurve read_spectrum_csv(const std::string &path);
void write_spectrum_csv(const std::string &path, const ScatteringCurve &curve);
void write_holes_csv(const std::string &path, const std::vector<HoleStatistics> &states);

}    // namespace cohesive_disk
