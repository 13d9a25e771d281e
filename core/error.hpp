#pragma once
// The one error type of core/: a ricecal::Error (base/error.hpp) whose
// message starts with a stable id and the place it refers to, e.g.
//   [core.scene.102] sphere 17: radius -0.001 m must be positive
//   [core.timestep.301] time_step_s = 5e-06 s exceeds the stable step 1.29e-06 s (rayleigh) ...
//   [core.run.501] step 1200 (t = 0.0024 s): sphere 17 has a non-finite position ...
// Ids: 1xx scene building, 2xx options/models, 3xx time step, 4xx output, 5xx a run that blew up.
#include <string>

#include "base/error.hpp"

namespace ricecal::core {

class Error : public ricecal::Error {
 public:
  Error(std::string id, std::string message) : ricecal::Error(std::move(id), "", std::move(message)) {}
  Error(std::string id, std::string location, std::string message)
      : ricecal::Error(std::move(id), std::move(location), std::move(message)) {}
};

// The former name, kept while callers move to core::Error.
using CoreError = Error;

}  // namespace ricecal::core
