// JSON forms of the analysis results, and the average of per-state results.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "force_statistics.h"
#include "fractal_fit.h"
#include "holes.h"

namespace cohesive_disk {

nlohmann::json to_json(const ForceStatistics &s);
nlohmann::json to_json(const FractalFit &f);
nlohmann::json to_json(const HoleStatistics &h);

// Mean over the objects of every number (and element-wise of every array of numbers), with
// KEY_err the standard error when there are several; a boolean is true if it is in all. An
// integer (a count) equal in every object stays that integer.
nlohmann::json average_json(const std::vector<nlohmann::json> &objects);

}    // namespace cohesive_disk
