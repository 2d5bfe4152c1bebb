#include "result_json.h"

#include <cmath>

namespace cohesive_disk {

nlohmann::json to_json(const ForceStatistics &s)
{
  std::vector<double> x_k(s.x_k.begin(), s.x_k.begin() + 7);
  return {{"N", s.N},
          {"n_pairs", s.n_pairs},
          {"n_contacts", s.n_contacts},
          {"n_distant", s.n_distant},
          {"z", s.z},
          {"z_contacts", s.z_contacts},
          {"z_distant", s.z_distant},
          {"z_plus", s.z_plus},
          {"z_minus", s.z_minus},
          {"z_zero", s.z_zero},
          {"z_active", s.z_active},
          {"z_star", s.z_star},
          {"x_k", x_k},
          {"x_more_than_6", s.x_k[7]},
          {"rattler_fraction", s.rattler_fraction},
          {"zero_force_fraction", s.zero_force_fraction},
          {"phi", s.phi},
          {"N_mean", s.N_mean},
          {"Ne_mean", s.Ne_mean},
          {"N_plus_mean", s.N_plus_mean},
          {"N_plus_rms", s.N_plus_rms},
          {"N_minus_mean", s.N_minus_mean},
          {"N_minus_rms", s.N_minus_rms},
          {"stress", {s.stress[0], s.stress[1], s.stress[2]}},
          {"pressure", s.pressure},
          {"P_star", s.P_star},
          {"F1", s.F1},
          {"tolerance", s.tolerance},
          {"percolating", s.percolating},
          {"F_perc", s.F_perc},
          {"rumpf_force", s.rumpf_force},
          {"rumpf_ratio", s.rumpf_ratio},
          {"rumpf_ratio_measured_d", s.rumpf_ratio_measured_d}};
}

nlohmann::json to_json(const FractalFit &f)
{
  return {{"dF", f.value.dF},
          {"xi", f.value.xi},
          {"ell", f.value.ell},
          {"cst", f.value.cst},
          {"dF_err", f.error.dF},
          {"xi_err", f.error.xi},
          {"ell_err", f.error.ell},
          {"cst_err", f.error.cst},
          {"chi2", f.chi2},
          {"reduced_chi2", f.reduced_chi2},
          {"n_points", f.n_points},
          {"iterations", f.iterations},
          {"minimised", f.minimised},
          {"converged", f.converged},
          {"reason", f.reason},
          {"k_min", f.k_min},
          {"k_max", f.k_max}};
}

nlohmann::json to_json(const HoleStatistics &h)
{
  return {{"count", h.count},
          {"wrapping", h.wrapping},
          {"percolating", h.percolating},
          {"Rw", h.Rw},
          {"R_mean", h.R_mean},
          {"R_max", h.R_max},
          {"empty_fraction", h.empty_fraction},
          {"wrapping_fraction", h.wrapping_fraction}};
}

nlohmann::json average_json(const std::vector<nlohmann::json> &objects)
{
  nlohmann::json out = objects.front();
  const double n = static_cast<double>(objects.size());
  for (auto &[key, value] : objects.front().items()) {
    if (value.is_number()) {
      double sum = 0, sum2 = 0;
      bool same_integer = value.is_number_integer();    // a count equal in every state
      for (const auto &o : objects) {
        const double v = o.at(key).get<double>();
        sum += v;
        sum2 += v * v;
        same_integer = same_integer && o.at(key) == value;
      }
      if (!same_integer) out[key] = sum / n;
      if (objects.size() > 1)
        out[key + "_err"] = std::sqrt(std::max(0.0, (sum2 - sum * sum / n) / (n - 1)) / n);
    } else if (value.is_boolean()) {
      bool all = true;
      for (const auto &o : objects)
        all = all && o.at(key).get<bool>();
      out[key] = all;
    } else if (value.is_array() && !value.empty() && value.front().is_number()) {
      std::vector<double> mean(value.size(), 0.0);
      for (const auto &o : objects)
        for (std::size_t i = 0; i < mean.size(); ++i)
          mean[i] += o.at(key).at(i).get<double>() / n;
      out[key] = mean;
    }
  }
  return out;
}

}    // namespace cohesive_disk
