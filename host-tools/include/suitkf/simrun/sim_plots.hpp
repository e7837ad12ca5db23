// SVG plots of a simulated run: per chosen joint, its joint angle (the rotation relative to its
// nearest sensed ancestor, degrees) over time, raw sensors vs filtered vs truth, and below it
// how far each angle is from the truth's.
#pragma once

#include <string>
#include <vector>

#include "suitkf/simrun/simulation.hpp"

namespace suitkf::simrun {

// Writes DIR/sim_JOINT.svg per joint; *written gets the paths. False with *error on a joint
// that carries no sensor or a file that cannot be written.
bool write_sim_plots(const SimResult& result, const std::vector<std::string>& joints,
                     const std::string& dir, std::vector<std::string>* written, std::string* error);

}  // namespace suitkf::simrun
