// core_bench: the engine's benchmarks from the command line.
//   core_bench dense-bed [threads] [cache_dir] [timed_steps] [skin_m] [liggghts-limits]
//   core_bench bonded-bending [threads]
// (`ricecal bench dense-bed --threads N [--json]` runs the first one too.)
#include <cstdio>
#include <cstdlib>
#include <string>

#include "dense_bed.hpp"

int main(int argc, char** argv) {
  using namespace ricecal::core::bench;
  const std::string what = argc > 1 ? argv[1] : "";
  const int threads = argc > 2 ? std::atoi(argv[2]) : 1;
  if (what == "dense-bed") {
    DenseBedOptions o;
    o.threads = threads;
    o.cache_dir = argc > 3 ? argv[3] : "bench_cache";
    if (argc > 4) o.timed_steps = std::atol(argv[4]);
    if (argc > 5) o.skin_m = std::atof(argv[5]);
    if (argc > 6) o.liggghts_limits = std::string(argv[6]) == "liggghts-limits";
    const auto r = run_dense_bed(o);
    std::printf("%s\n%s\n", r.brief_report().c_str(), r.json().c_str());
    return 0;
  }
  if (what == "bonded-bending") {
    BondedBendingOptions o;
    o.threads = threads;
    std::printf("%s\n", run_bonded_bending(o).brief_report().c_str());
    return 0;
  }
  std::fprintf(stderr, "usage: core_bench dense-bed [threads] [cache_dir] | bonded-bending [threads]\n");
  return 2;
}
