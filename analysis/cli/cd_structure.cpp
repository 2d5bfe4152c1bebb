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
#include "structure_analysis.h"

using namespace cohesive_disk;

static const char *kUsage =
    R"(usage: cd-structure --atoms FILE [--contacts FILE] [--json OUT] [options]
       cd-structure --fit-input CSV --phi PHI [--json OUT] [--fit-kmin K --fit-kmax K]
  --contacts FILE    optional: everything here needs the positions alone; when given, the
                     two files are checked against each other as by the other programs
  --timestep T       one timestep (default: I(k) averaged over every state, standard errors)
  --a A              length unit (default: largest diameter)
  --spacing D        grid spacing, in (0, a/2] (default a/100)
  --nbins B          number of logarithmic |k| bins (default 60); --linear-bins for linear ones
  --fit-kmin K --fit-kmax K   k range of the fit (default: all k <= 2 pi / a)
  --fit-background B flat (default: the constant Cst of eq. (sk-exp)) or self (Cst times the
                     shape of the disks' self term I_self(k), from the states or the CSV)
  --no-fit           skip the fit of eq. (sk-exp)
  --min-hole-nodes N smallest hole counted (default 1 node)
  --hole-connectivity C   4 (default) or 8 neighbours of an empty node
  --csv-prefix P     write P_Ik.csv (k, I, I_err, ..., I_self) and P_holes.csv (nodes, R_H, wraps)
  --fit-input CSV    fit a given I(k) (columns k, I and optionally I_err, I_err_modes, I_self)
                     instead of a state,
                     with --phi PHI in (0, 1); converged = minimised and reduced chi2 <= 10
JSON: k, I, I_err, I_self, fit{dF, xi, ell, cst, dF_err, xi_err, ...}, holes{count, Rw, ...}
)";

// Options that describe the states, meaningless with --fit-input.
static const char *const kStateOnly[] = {
    "atoms", "contacts",       "timestep",    "spacing",
    "nbins", "min-hole-nodes", "linear-bins", "hole-connectivity"};

// Reads the options and the states (or the I(k) of --fit-input), computes, writes the JSON.
static void analyse(const Arguments &args)
{
  nlohmann::json out;
  ScatteringCurve curve;
  const bool fit_input = args.has("fit-input");
  double phi = 0.0, a = args.number("a", 1.0, above(0.0));
  const double k_lo = args.number("fit-kmin", 0.0, at_least(0.0));
  if (args.has("fit-kmax")) args.number("fit-kmax", 1.0, above(k_lo));
  if (fit_input) {
    for (const char *name : kStateOnly)
      if (args.has(name))
        throw std::invalid_argument(std::string("option --") + name +
                                    " describes a state: not used with --fit-input");
    if (!args.has("phi")) throw std::invalid_argument("--fit-input needs --phi in (0, 1)");
    phi = args.number("phi", 0.0, between(0.0, 1.0, false, false));
    curve = read_spectrum_csv(args.text("fit-input"));
  } else {
    if (args.has("phi"))
      throw std::invalid_argument("option --phi is used with --fit-input only (a state gives phi)");
    StructureOptions opt;
    opt.bins = static_cast<int>(args.integer("nbins", 60, between(1, 1e6, true, true)));
    opt.logarithmic_bins = !args.has("linear-bins");
    opt.min_hole_nodes = args.integer("min-hole-nodes", 1, at_least(1));
    opt.hole_connectivity =
        static_cast<int>(args.integer("hole-connectivity", 4, between(4, 8, true, true)));
    if (opt.hole_connectivity != 4 && opt.hole_connectivity != 8)
      throw std::invalid_argument("option --hole-connectivity must be 4 or 8, got " +
                                  std::to_string(opt.hole_connectivity));
    if (args.has("spacing")) args.number("spacing", 0.01, above(0.0));
    const std::vector<State> states = read_positions(args);    // I(k), holes: positions only
    a = length_unit(args, states);
    // the grid must resolve the disks: at least two nodes across the largest one
    opt.spacing = args.number("spacing", a / 100.0, between(0.0, a / 2.0, false, true));
    const StructureResult r = analyse_structure(states, opt);
    curve = r.curve;
    phi = r.phi;
    std::vector<nlohmann::json> holes;
    int percolating_states = 0;
    for (const HoleStatistics &h : r.holes) {
      holes.push_back(to_json(h));
      percolating_states += h.percolating ? 1 : 0;
    }
    out = {{"n_states", states.size()},
           {"phi", phi},
           {"phi_grid", r.last.phi_grid},
           {"parseval_sum_I_over_A", r.last.sum_I_over_A},
           {"I_zero", r.last.I_zero},
           {"spacing", opt.spacing},
           {"a", a},
           {"k_lo", curve.k_lo},
           {"k_hi", curve.k_hi},
           {"n_modes", curve.n_modes},
           {"holes", average_json(holes)},
           {"grid", {{"nx", r.nx}, {"ny", r.ny}}},
           {"seconds", {{"fft", r.fft_seconds}, {"binning", r.binning_seconds}}}};
    out["holes"]["percolating_states"] = percolating_states;
    out["holes"]["percolating"] = percolating_states > 0;    // empty space wraps in some state
    if (args.has("csv-prefix")) write_holes_csv(args.text("csv-prefix") + "_holes.csv", r.holes);
  }
  out["k"] = curve.k;
  out["I"] = curve.I;
  out["I_err"] = curve.I_err;
  // the weights of the fit: the speckle errors of the mode counts when known
  const bool modes_known = curve.I_err_modes.size() == curve.I.size();
  if (modes_known) out["I_err_modes"] = curve.I_err_modes;
  const bool self_known = curve.I_self.size() == curve.I.size();
  if (self_known) out["I_self"] = curve.I_self;
  const std::string background = args.choice("fit-background", "flat", {"flat", "self"});
  if (background == "self" && !self_known)
    throw std::invalid_argument("option --fit-background self needs the column I_self in " +
                                args.text("fit-input") + " (cd-structure --csv-prefix writes it)");
  if (args.has("csv-prefix")) write_spectrum_csv(args.text("csv-prefix") + "_Ik.csv", curve);
  if (!args.has("no-fit")) {
    const double k_hi = args.number("fit-kmax", 2 * M_PI / a, above(k_lo));
    try {
      const std::vector<double> shape =
          background == "self" ? curve.I_self : std::vector<double>(curve.k.size(), 1.0);
      const FractalFit fit = fit_fractal_blob(
          curve.k, curve.I, modes_known ? curve.I_err_modes : curve.I_err, phi, k_lo, k_hi, shape);
      out["fit"] = to_json(fit);
      out["fit"]["weights"] = modes_known ? "I_err_modes" : "I_err";
      out["fit"]["background"] = background;
      out["fit"]["amplitude"] = fit.amplitude;
      out["fit"]["amplitude_err"] = fit.amplitude_error;
      std::vector<double> fitted_k;    // the points of the fit, where `residuals` are
      for (std::size_t i = 0; i < curve.k.size(); ++i)
        if (curve.k[i] >= k_lo && curve.k[i] <= k_hi && curve.I[i] > 0.0)
          fitted_k.push_back(curve.k[i]);
      out["fit"]["k_fitted"] = fitted_k;
      out["fit"]["residuals"] = fit.residuals;
      std::vector<double> model;    // eq. (sk-exp) at every k, for the pictures
      for (std::size_t i = 0; i < curve.k.size(); ++i)
        model.push_back(fractal_blob_model(curve.k[i], fit, phi, shape[i]));
      out["fit"]["I_model"] = model;
    } catch (const std::runtime_error &e) {    // too few points: the rest is still useful
      out["fit"] = {{"converged", false}, {"error", e.what()}};
    }
    out["fit"]["phi"] = phi;
  }
  write_json(args, out);
}

int main(int argc, char **argv)
{
  return run_program("cd-structure", kUsage, argc, argv,
                     {"spacing", "nbins", "fit-kmin", "fit-kmax", "min-hole-nodes", "csv-prefix",
                      "fit-input", "phi", "hole-connectivity", "fit-background"},
                     {"linear-bins", "no-fit"}, analyse);
}
