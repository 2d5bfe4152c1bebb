#include "structure_analysis.h"

#include <algorithm>
#include <cmath>

#include "disk_self_scattering.h"

namespace cohesive_disk {

StructureResult analyse_structure(const std::vector<State> &states, const StructureOptions &opt)
{
  StructureResult out;
  double k_min = INFINITY, k_max = 0.0;
  for (const State &s : states) {
    k_min = std::min(k_min, 2.0 * M_PI / std::max(s.box.lx(), s.box.ly()));
    const double dx = s.box.lx() / grid_nodes(s.box.lx(), opt.spacing);
    const double dy = s.box.ly() / grid_nodes(s.box.ly(), opt.spacing);
    k_max = std::max(k_max, 1.0001 * std::hypot(M_PI / dx, M_PI / dy));
    out.phi += s.solid_fraction() / states.size();
  }
  const std::vector<double> edges =
      k_bin_edges(0.9999 * k_min, k_max, opt.bins, opt.logarithmic_bins);
  std::vector<BinnedIntensity> spectra;
  for (const State &s : states) {
    const SolidIndicator grid = solid_indicator(s, opt.spacing);
    out.nx = grid.nx;
    out.ny = grid.ny;
    out.holes.push_back(find_holes(grid, opt.min_hole_nodes, opt.hole_connectivity));
    spectra.push_back(scattering_function(grid, edges));
    out.fft_seconds += spectra.back().fft_seconds;
    out.binning_seconds += spectra.back().binning_seconds;
  }
  out.curve = average_intensity(spectra);
  out.curve.I_self.assign(out.curve.k.size(), 0.0);
  for (const State &s : states) {
    const std::vector<double> self = disk_self_intensity(s, out.curve.k);
    for (std::size_t b = 0; b < self.size(); ++b)
      out.curve.I_self[b] += self[b] / states.size();
  }
  out.last = spectra.back();
  return out;
}

}    // namespace cohesive_disk
