// Geometry of a set of states (section V): I(k) on common |k| bins averaged over the states
// (with the disks' self term at the bins' k), and the holes of every state. The front end of cd-structure.
#pragma once

#include <vector>

#include "holes.h"
#include "scattering_function.h"
#include "state.h"

namespace cohesive_disk {

struct StructureOptions {
  double spacing = 0.01;    // grid spacing (a / 100)
  int bins = 60;
  bool logarithmic_bins = true;
  long min_hole_nodes = 1;
  int hole_connectivity = 4;    // 4 or 8 neighbours of an empty node
};

struct StructureResult {
  ScatteringCurve curve;
  std::vector<HoleStatistics> holes;    // per state
  double phi = 0;                       // mean solid fraction of the states
  BinnedIntensity last;                 // the last state's binned spectrum (Parseval, I(0))
  long nx = 0, ny = 0;                  // grid of the last state
  double fft_seconds = 0, binning_seconds = 0;
};

// Bins from 2 pi / L_max to the corner of the largest Brillouin zone, common to all states.
StructureResult analyse_structure(const std::vector<State> &states, const StructureOptions &opt);

}    // namespace cohesive_disk
