#pragma once
// The one error type of core/: every message starts with a stable id and the
// place it refers to, e.g.
//   [core.scene.102] sphere 17: radius -0.001 m must be positive
//   [core.timestep.301] time_step_s = 5e-06 s exceeds the stable step 1.29e-06 s (rayleigh) ...
// Ids: 1xx scene building, 2xx options/models, 3xx time step, 4xx output.
#include <stdexcept>
#include <string>

namespace ricecal::core {

class CoreError : public std::runtime_error {
 public:
  CoreError(std::string id, const std::string& message)
      : std::runtime_error("[" + id + "] " + message), id_(std::move(id)) {}
  const std::string& id() const { return id_; }

 private:
  std::string id_;
};

}  // namespace ricecal::core
