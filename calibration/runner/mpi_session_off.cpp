// MPI mode when ricecal is built without MPI (RICECAL_MPI off): the session
// is never active, so runners use their thread pool; being started by an MPI
// launcher with several ranks is an error (every rank would run the whole
// study and write the same store).
#include "calibration/error.hpp"
#include "calibration/runner/detail/dispatch.hpp"
#include "calibration/runner/mpi_session.hpp"

#include <cstdlib>
#include <string>

namespace ricecal::calibration {

MpiSession::MpiSession(int&, char**&) {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"}) {
    const char* n = std::getenv(v);
    if (n && std::atoi(n) > 1)
      throw Error("runner.mpi.321", v,
                  "started by an MPI launcher with " + std::string(n) +
                      " ranks, but this ricecal was built without MPI; rebuild with -DRICECAL_MPI=ON (needs "
                      "libopenmpi-dev) or run without mpirun and set --jobs");
  }
}
MpiSession::~MpiSession() = default;
MpiSession* MpiSession::current() { return nullptr; }
bool MpiSession::built_with_mpi() { return false; }
void MpiSession::serve(const SimulatorFactory&) {}

std::unique_ptr<detail::Dispatch> detail::make_mpi_dispatch(const MpiSession&) { return nullptr; }

}  // namespace ricecal::calibration
