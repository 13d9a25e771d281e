#pragma once
// MPI mode: `mpirun -n K ricecal run STUDY`. Rank 0 does everything a study
// does (schedules, writes the run store, fits, reports); ranks 1..K-1 only
// run simulations, one at a time each, built from the spec that comes with
// each run. A verb sets it up like this:
//
//   MpiSession mpi(argc, argv);                 // first thing in main
//   if (mpi.is_worker()) { mpi.serve(); return 0; }
//   ... the study as usual: every Runner of this process sends its runs to
//   ... the workers while `mpi` is alive (RunnerOptions::mpi = true)
//
// Outside mpirun (or when ricecal was built without MPI) the session is
// inactive and runners use their thread pool, so the verb needs no #ifdef.
// Errors: runner.mpi.321 launched with several ranks by a ricecal built
// without MPI; runner.mpi.322 an MPI call failed.
#include "calibration/runner/simulator.hpp"

#include <memory>

namespace ricecal::calibration {

class MpiSession {
 public:
  // Starts MPI when an MPI launcher started this process (mpirun sets
  // OMPI_COMM_WORLD_SIZE, PMI and PMIx launchers PMI_SIZE / PMIX_RANK).
  MpiSession(int& argc, char**& argv);
  // On rank 0 tells the workers to stop (also when a study ends by an
  // error); then finalises MPI.
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return size_ > 1; }     // there are worker ranks
  bool is_worker() const { return rank_ > 0; }  // call serve(), then leave main
  int rank() const { return rank_; }
  int size() const { return size_; }
  int workers() const { return size_ > 1 ? size_ - 1 : 0; }

  // The worker's loop: receives a run, builds its simulator from the spec
  // with `factory` (the same one rank 0's runners use), runs it (a failure
  // retried once) and sends the result back; returns when rank 0 ends the
  // session. Simulators are kept per spec between runs.
  void serve(const SimulatorFactory& factory = make_simulator);

  // The session alive in this process, if any.
  static MpiSession* current();
  // Whether this ricecal was built with MPI (RICECAL_MPI).
  static bool built_with_mpi();

 private:
  int rank_ = 0;
  int size_ = 1;
  bool started_ = false;  // we initialised MPI, so we finalise it
};

}  // namespace ricecal::calibration
