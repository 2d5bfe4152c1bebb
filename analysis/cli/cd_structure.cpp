// cd-structure: scattering function I(k) of the solid indicator averaged over states, its fit by
// the fractal-blob form eq. (sk-exp), and the holes (section V of the paper).
#include <cmath>
#include <fstream>

#include "command_line.h"
#include "fractal_fit.h"
#include "holes.h"
#include "result_json.h"
#include "scattering_function.h"
#include "spectrum_csv.h"

using namespace cohesive_disk;

static const char *kUsage =
    R"(usage: cd-structure --atoms FILE --contacts FILE [--json OUT] [options]
       cd-structure --fit-input CSV --phi PHI [--json OUT] [--fit-kmin K --fit-kmax K]
  --timestep T       one timestep (default: I(k) averaged over every state, standard errors)
  --a A              length unit (default: largest diameter)
  --spacing D        grid spacing (default a/100)
  --nbins B          number of logarithmic |k| bins (default 60); --linear-bins for linear ones
  --fit-kmin K --fit-kmax K   k range of the fit (default: all k <= 2 pi / a)
  --no-fit           skip the fit of eq. (sk-exp)
  --min-hole-nodes N smallest hole counted (default 1 node)
  --csv-prefix P     write P_Ik.csv (k, I, I_err) and P_holes.csv (nodes, R_H, wraps)
  --fit-input CSV    fit a given I(k) (columns k, I and optionally I_err) instead of a state
JSON: k, I, I_err, fit{dF, xi, ell, cst, dF_err, xi_err, ...}, holes{count, Rw, percolating, ...}
)";

int main(int argc, char **argv)
{
  return run_program("cd-structure", kUsage, argc, argv,
                     {"spacing", "nbins", "fit-kmin", "fit-kmax", "min-hole-nodes", "csv-prefix",
                      "fit-input", "phi"},
                     {"linear-bins", "no-fit"}, [](const Arguments &args) {
                       nlohmann::json out;
                       ScatteringCurve curve;
                       double phi = args.number("phi", 0.0), a = args.number("a", 1.0);
                       if (args.has("fit-input")) {
                         curve = read_spectrum_csv(args.text("fit-input"));
                         if (!(phi > 0.0))
                           throw std::invalid_argument("--fit-input needs --phi > 0");
                       } else {
                         const std::vector<State> states = read_states(args);
                         a = length_unit(args, states);
                         const double spacing = args.number("spacing", a / 100.0);
                         double k_min = INFINITY, k_max = 0.0;
                         phi = 0.0;
                         for (const State &s : states) {
                           k_min = std::min(k_min, 2.0 * M_PI / std::max(s.box.lx(), s.box.ly()));
                           const double dx = s.box.lx() / grid_nodes(s.box.lx(), spacing);
                           const double dy = s.box.ly() / grid_nodes(s.box.ly(), spacing);
                           k_max = std::max(k_max, 1.0001 * std::hypot(M_PI / dx, M_PI / dy));
                           phi += s.solid_fraction() / states.size();
                         }
                         const std::vector<double> edges = k_bin_edges(
                             0.9999 * k_min, k_max, static_cast<int>(args.integer("nbins", 60)),
                             !args.has("linear-bins"));
                         std::vector<BinnedIntensity> spectra;
                         std::vector<nlohmann::json> holes;
                         std::vector<HoleStatistics> all_holes;
                         double fft_seconds = 0, binning_seconds = 0;
                         long grid_shape[2] = {0, 0};
                         for (const State &s : states) {
                           const SolidIndicator grid = solid_indicator(s, spacing);
                           grid_shape[0] = grid.nx;
                           grid_shape[1] = grid.ny;
                           all_holes.push_back(find_holes(grid, args.integer("min-hole-nodes", 1)));
                           holes.push_back(to_json(all_holes.back()));
                           spectra.push_back(scattering_function(grid, edges));
                           fft_seconds += spectra.back().fft_seconds;
                           binning_seconds += spectra.back().binning_seconds;
                         }
                         curve = average_intensity(spectra);
                         out = {{"n_states", states.size()},
                                {"phi", phi},
                                {"phi_grid", spectra.back().phi_grid},
                                {"parseval_sum_I_over_A", spectra.back().sum_I_over_A},
                                {"I_zero", spectra.back().I_zero},
                                {"spacing", spacing},
                                {"a", a},
                                {"k_lo", curve.k_lo},
                                {"k_hi", curve.k_hi},
                                {"n_modes", curve.n_modes},
                                {"holes", average_json(holes)},
                                {"grid", {{"nx", grid_shape[0]}, {"ny", grid_shape[1]}}},
                                {"seconds", {{"fft", fft_seconds}, {"binning", binning_seconds}}}};
                         int percolating_states = 0;
                         for (const HoleStatistics &h : all_holes)
                           percolating_states += h.percolating ? 1 : 0;
                         out["holes"]["percolating_states"] = percolating_states;
                         out["holes"]["percolating"] =
                             percolating_states > 0;    // empty space wraps in some state
                         if (args.has("csv-prefix"))
                           write_holes_csv(args.text("csv-prefix") + "_holes.csv", all_holes);
                       }
                       out["k"] = curve.k;
                       out["I"] = curve.I;
                       out["I_err"] = curve.I_err;
                       if (args.has("csv-prefix"))
                         write_spectrum_csv(args.text("csv-prefix") + "_Ik.csv", curve);
                       if (!args.has("no-fit")) {
                         const double k_lo = args.number("fit-kmin", 0.0),
                                      k_hi = args.number("fit-kmax", 2 * M_PI / a);
                         const FractalFit fit =
                             fit_fractal_blob(curve.k, curve.I, curve.I_err, phi, k_lo, k_hi);
                         out["fit"] = to_json(fit);
                         out["fit"]["phi"] = phi;
                         std::vector<double> model;    // eq. (sk-exp) at every k, for the pictures
                         for (double k : curve.k)
                           model.push_back(fractal_blob_intensity(k, fit.value, phi));
                         out["fit"]["I_model"] = model;
                       }
                       write_json(args, out);
                     });
}
