// What `limbmpc model` prints: the quasistatic model and its linearisation
// at one configuration (g, J, dq/dx_eq Eq. 17, df/dx_eq Eq. 19, ...), as a
// JSON document. The CLI prints it; the Python module returns it as arrays.
#pragma once

#include <vector>

#include "common/json.hpp"
#include "experiment/config/config.hpp"

namespace limbmpc::experiment {

struct ModelRequest {
  std::vector<double> q;   // link angles from horizontal, one per link
  bool world = false;      // the leg MuJoCo simulates, read off the scene at q, instead of the controller's model
  bool geometric = false;  // keep d(J^T)/dq f, the term Eq. 17 drops
};

// Throws std::invalid_argument for a q of the wrong length.
Json model_json(const Config& config, const ModelRequest& request);

}  // namespace limbmpc::experiment
