// A simulated run's report: one JSON object (every figure, the frames' accounting, the sensor
// model as used) and the table `suitkf sim` prints.
#pragma once

#include <string>

#include "suitkf/simrun/simulation.hpp"

namespace suitkf::simrun {

std::string report_json(const SimOptions& options, const SimResult& result);
std::string report_table(const SimOptions& options, const SimResult& result);

}  // namespace suitkf::simrun
