#include "dense_bed.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>

#include "../error.hpp"
#include "../simulation.hpp"
#include "base/atomic_file.hpp"

namespace ricecal::core::bench {

namespace {

constexpr double kRadius = 1.25e-3, kHalf = 0.03;

MaterialId add_grain(Scene& scene) {
  const MaterialId m = scene.add_material({"grain", 2.8735e8, 0.34, 1005});
  scene.set_pair(m, m, {.restitution = 0.383, .friction = 0.898, .rolling_friction = 0.05});
  return m;
}

void add_box(Scene& scene, MaterialId m) {
  scene.add_wall({.name = "floor", .shape = Plane{{0, 0, 0}, {0, 0, 1}}, .material = m});
  scene.add_wall({.name = "x-", .shape = Plane{{-kHalf, 0, 0}, {1, 0, 0}}, .material = m});
  scene.add_wall({.name = "x+", .shape = Plane{{kHalf, 0, 0}, {-1, 0, 0}}, .material = m});
  scene.add_wall({.name = "y-", .shape = Plane{{0, -kHalf, 0}, {0, 1, 0}}, .material = m});
  scene.add_wall({.name = "y+", .shape = Plane{{0, kHalf, 0}, {0, -1, 0}}, .material = m});
}

// FNV-1a over the bytes of every sphere's position, velocity and spin.
std::string state_digest(const Simulation& sim) {
  std::uint64_t h = 14695981039346656037ull;
  auto add = [&h](const Vec3& a) {
    unsigned char bytes[3 * sizeof(double)];
    const double xyz[3] = {a.x(), a.y(), a.z()};
    std::memcpy(bytes, xyz, sizeof bytes);
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  };
  for (int i = 0; i < sim.sphere_count(); ++i) add(sim.position(i)), add(sim.velocity(i)), add(sim.angular_velocity(i));
  char text[17];
  std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(h));
  return text;
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// Random, non-overlapping insertion in the anchor's region (LIGGGHTS insert/pack), velocity -0.5 m/s.
Scene poured_scene(int count) {
  Scene scene;
  const MaterialId m = add_grain(scene);
  add_box(scene, m);
  std::mt19937_64 rng(32452843);
  auto uniform = [&rng](double lo, double hi) {
    return lo + (hi - lo) * (static_cast<double>(rng() >> 11) * 0x1.0p-53);
  };
  const double lo_xy = -0.0285 + kRadius, hi_xy = 0.0285 - kRadius, lo_z = 0.0015 + kRadius, hi_z = 0.148 - kRadius;
  // cell grid of side 2r for the overlap check
  const double cell = 2 * kRadius;
  const int nx = static_cast<int>((hi_xy - lo_xy) / cell) + 1, nz = static_cast<int>((hi_z - lo_z) / cell) + 1;
  std::vector<std::vector<Vec3>> cells(static_cast<std::size_t>(nx) * nx * nz);
  auto index = [&](int ix, int iy, int iz) { return (static_cast<std::size_t>(iz) * nx + iy) * nx + ix; };
  int placed = 0;
  for (long attempt = 0; placed < count && attempt < 100L * count; ++attempt) {
    const Vec3 x(uniform(lo_xy, hi_xy), uniform(lo_xy, hi_xy), uniform(lo_z, hi_z));
    const int cx = static_cast<int>((x.x() - lo_xy) / cell), cy = static_cast<int>((x.y() - lo_xy) / cell),
              cz = static_cast<int>((x.z() - lo_z) / cell);
    bool free = true;
    for (int dz = -1; dz <= 1 && free; ++dz)
      for (int dy = -1; dy <= 1 && free; ++dy)
        for (int dx = -1; dx <= 1 && free; ++dx) {
          const int ix = cx + dx, iy = cy + dy, iz = cz + dz;
          if (ix < 0 || iy < 0 || iz < 0 || ix >= nx || iy >= nx || iz >= nz) continue;
          for (const Vec3& y : cells[index(ix, iy, iz)])
            if ((x - y).squaredNorm() < 4 * kRadius * kRadius) free = false;
        }
    if (!free) continue;
    cells[index(cx, cy, cz)].push_back(x);
    ++placed;
  }
  if (placed < count) throw Error("core.bench.501", "could not place " + std::to_string(count) + " spheres");
  // add in spatial (cell) order: neighbours in space are neighbours in memory
  for (const auto& c : cells)
    for (const Vec3& x : c) scene.add_sphere(x, kRadius, m, {0, 0, -0.5});
  return scene;
}

std::string cache_name(const DenseBedOptions& o) {
  std::ostringstream s;
  // v1: poured with the LIGGGHTS contact limits; v2: with core's defaults (the bed differs)
  s << o.cache_dir << "/dense_bed_" << o.spheres << "_" << o.pour_time_s << "s_" << (o.liggghts_limits ? "v1" : "v2")
    << ".txt";
  return s.str();
}

}  // namespace

std::string DenseBedResult::json() const {
  // nlohmann writes a non-finite number as null (a timer that read zero) and escapes the
  // strings (a cache folder may hold any character).
  const nlohmann::ordered_json j = {{"benchmark", "dense-bed"},
                                    {"spheres", spheres},
                                    {"threads", threads},
                                    {"steps", steps},
                                    {"wall_seconds", wall_seconds},
                                    {"cpu_seconds", cpu_seconds},
                                    {"skin_m", skin_m},
                                    {"particle_steps_per_s", particle_steps_per_s},
                                    {"contacts_per_sphere", contacts_per_sphere},
                                    {"bytes_per_sphere", bytes_per_sphere},
                                    {"neighbour_rebuilds", neighbour_rebuilds},
                                    {"state_digest", state_digest},
                                    {"bed_from_cache", bed_from_cache},
                                    {"cache_file", cache_file}};
  return j.dump();
}

std::string DenseBedResult::brief_report() const {
  std::ostringstream s;
  s << "dense bed: " << spheres << " spheres, " << threads << " thread(s), " << steps << " steps in " << wall_seconds
    << " s (cpu " << cpu_seconds << " s) = " << particle_steps_per_s << " particle-steps/s; " << contacts_per_sphere
    << " contacts/sphere, " << bytes_per_sphere << " bytes/sphere, " << neighbour_rebuilds << " rebuilds (skin "
    << skin_m * 1e3 << " mm), state " << state_digest << (bed_from_cache ? " (bed from cache " : " (bed poured now, ")
    << cache_file << ")";
  return s.str();
}

DenseBedResult run_dense_bed(const DenseBedOptions& o) {
  DenseBedResult r;
  r.cache_file = cache_name(o);
  std::vector<std::array<double, 9>> bed;
  if (std::ifstream in(r.cache_file); in) {
    std::array<double, 9> row;
    while (in >> row[0] >> row[1] >> row[2] >> row[3] >> row[4] >> row[5] >> row[6] >> row[7] >> row[8])
      bed.push_back(row);
    // A cache is used only when complete: its last line "end N" counts the rows
    // (a file cut off mid-number, or one from before the marker, is poured again).
    in.clear();
    std::string end;
    long count = -1;
    in >> end >> count;
    r.bed_from_cache = end == "end" && count == o.spheres && static_cast<int>(bed.size()) == o.spheres;
    if (!r.bed_from_cache) bed.clear();
  }
  if (!r.bed_from_cache) {
    const auto t0 = std::chrono::steady_clock::now();
    Simulation pour(poured_scene(o.spheres), {.time_step_s = o.pour_time_step_s,
                                              .rolling_model = "cdt",
                                              .total_tangential_limit = !o.liggghts_limits,
                                              .clip_tensile_normal = !o.liggghts_limits,
                                              .threads = o.threads});
    const long steps = static_cast<long>(o.pour_time_s / o.pour_time_step_s);
    for (long k = 0; k < steps; k += 5000) {
      pour.run_steps(std::min(5000L, steps - k));
      if (o.verbose)
        std::fprintf(stderr, "pour: t = %.3f s, kinetic %.3g J, %d contacts\n", pour.time(), pour.energies().kinetic,
                     pour.contact_count());
    }
    r.pour_wall_seconds = seconds_since(t0);
    for (int i = 0; i < pour.sphere_count(); ++i) {
      const Vec3 x = pour.position(i), v = pour.velocity(i), w = pour.angular_velocity(i);
      bed.push_back({x.x(), x.y(), x.z(), v.x(), v.y(), v.z(), w.x(), w.y(), w.z()});
    }
    std::filesystem::create_directories(o.cache_dir);
    std::ostringstream out;
    out.precision(17);
    for (const auto& row : bed) {
      for (double v : row) out << v << ' ';
      out << '\n';
    }
    out << "end " << bed.size() << '\n';
    ricecal::write_file_atomically(r.cache_file, out.str(), "core.bench.401");  // whole or absent
  }
  // spatial sort (cells of one diameter, z-y-x order, as LIGGGHTS sorts its
  // atoms): spheres near in space are near in memory (a Morton order measured
  // 4 % slower)
  auto cell_key = [](const std::array<double, 9>& row) {
    auto c = [](double x) { return static_cast<long>(std::floor((x + 0.1) / (2 * kRadius))); };
    return (c(row[2]) * 1000 + c(row[1])) * 1000 + c(row[0]);
  };
  std::stable_sort(bed.begin(), bed.end(), [&](const auto& a, const auto& b) { return cell_key(a) < cell_key(b); });
  Scene scene;
  const MaterialId m = add_grain(scene);
  add_box(scene, m);
  for (const auto& row : bed)
    scene.add_sphere({row[0], row[1], row[2]}, kRadius, m, {row[3], row[4], row[5]}, {row[6], row[7], row[8]});
  Simulation sim(std::move(scene), {.time_step_s = 2e-6,
                                    .rolling_model = "cdt",
                                    .total_tangential_limit = !o.liggghts_limits,
                                    .clip_tensile_normal = !o.liggghts_limits,
                                    .skin_m = o.skin_m,
                                    .threads = o.threads});
  sim.run_steps(200);  // warm-up (history builds, caches fill)
  const int rebuilds0 = sim.summary().neighbour_rebuilds;
  const auto t0 = std::chrono::steady_clock::now();
  const std::clock_t c0 = std::clock();
  sim.run_steps(o.timed_steps);
  r.cpu_seconds = static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC;
  r.wall_seconds = seconds_since(t0);
  r.spheres = sim.sphere_count();
  r.skin_m = sim.neighbour_skin();
  r.threads = o.threads;
  r.steps = o.timed_steps;
  r.particle_steps_per_s = r.spheres * static_cast<double>(r.steps) / r.wall_seconds;
  r.contacts_per_sphere = static_cast<double>(sim.contact_count()) / r.spheres;
  r.bytes_per_sphere = sim.bytes_per_sphere();
  r.neighbour_rebuilds = sim.summary().neighbour_rebuilds - rebuilds0;
  r.state_digest = state_digest(sim);
  return r;
}

}  // namespace ricecal::core::bench
