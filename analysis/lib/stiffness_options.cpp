#include "stiffness_options.h"

namespace cohesive_disk {

RigidityOptions read_stiffness_options(const Arguments &args,
                                       const StateDescription &description)
{
  RigidityOptions options;
  options.model = parse_rigidity_model(args.text("model", "friction"));
  ContactStiffness &k = options.stiffness;
  k.kn = coefficient(args, description, "kn", 1e5, above(0.0));
  k.kt = coefficient(args, description, "kt", k.kn, above(0.0));
  k.kr = coefficient(args, description, "kr", 0.0, above(0.0), true);    // 0: from a, later
  k.f0 = coefficient(args, description, "f0", 1.0, at_least(0.0));
  k.d0 = coefficient(args, description, "d0", 1e-3, above(0.0), true);
  return options;
}

void complete_stiffness_options(const Arguments &args, const std::vector<State> &states,
                                RigidityOptions &options)
{
  options.length_unit = length_unit(args, states);
  ContactStiffness &k = options.stiffness;
  if (k.kr == 0.0) k.kr = 1e-4 * k.kn * options.length_unit * options.length_unit;
}

nlohmann::json run_output(const nlohmann::json &per_state, const RigidityOptions &options,
                          const Arguments &args, const StateDescription &description)
{
  const ContactStiffness &k = options.stiffness;
  nlohmann::json out = per_state.back();
  out["parameters"] = {{"kn", k.kn}, {"kt", k.kt}, {"kr", k.kr},
                       {"f0", k.f0}, {"d0", k.d0}, {"a", options.length_unit}};
  out["atoms"] = args.text("atoms");
  out["description"] =
      description.path.empty() ? nlohmann::json() : nlohmann::json(description.path);
  out["contacts"] = args.text("contacts");
  if (per_state.size() > 1) out["states"] = per_state;
  return out;
}

}    // namespace cohesive_disk
