// Simulation: what a caller changes between steps (loads, prescribed spins,
// time step and damping for the next phase), the readouts that need more
// than a store (orientation, the contact visitor), and how a run that blew up
// is stopped.
#include <cmath>
#include <sstream>

#include "detail/state.hpp"
#include "detail/wall_geometry.hpp"
#include "error.hpp"
#include "models/model_registry.hpp"
#include "simulation.hpp"

namespace ricecal::core {

namespace {
void check_id(bool ok, const char* what, int id, int count) {
  if (!ok)
    throw Error("core.read.150", std::string(what) + " id " + std::to_string(id) + " does not exist (" +
                                     std::to_string(count) + " in the simulation)");
}
std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

namespace detail {

void blow_up(const State& s, const std::string& cause) {
  std::string limit = "the time step " + num(s.dt) + " s (" + s.step_limit + "; stable step " +
                      num(s.estimate.stable_s) + " s, limited by " + s.estimate.limited_by;
  if (s.dt > s.estimate.stable_s)
    limit += "; the step is " + num(s.dt / s.estimate.stable_s) + "x the stable one (allow_unstable_time_step)";
  throw Error("core.run.501", "step " + std::to_string(s.steps) + " (t = " + num(s.t) + " s)",
              cause + "; " + limit + "). Reduce time_step_s or check the scene's stiffness, mass and speeds");
}

void check_state(const State& s) {
  const auto& sp = s.sp;
  for (int i = 0; i < sp.size(); ++i)
    if (!sp.x[i].allFinite() || !sp.v[i].allFinite() || !sp.w[i].allFinite())
      blow_up(s, "sphere " + std::to_string(i) + " has a non-finite position or velocity");
  for (int c = 0; c < s.cl.size(); ++c)
    if (!s.cl.x[c].allFinite() || !s.cl.v[c].allFinite() || !s.cl.L[c].allFinite())
      blow_up(s, "clump " + std::to_string(c) + " has a non-finite position or velocity");
  for (std::size_t h = 0; h < s.hinged.size(); ++h)
    if (!std::isfinite(s.hinged[h].theta) || !std::isfinite(s.hinged[h].theta_dot))
      blow_up(s, "hinged body " + std::to_string(h) + " has a non-finite angle or rate");
}

}  // namespace detail

Quat Simulation::sphere_orientation(SphereId s) const {
  check_id(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  const int c = s_->sp.clump[s];
  if (c >= 0) return s_->cl.q[c];
  if (s_->sp.q.empty())
    throw Error("core.read.152", "/track_sphere_orientation",
                "sphere " + std::to_string(s) +
                    ": free spheres' orientations are integrated only with "
                    "SimulationOptions::track_sphere_orientation = true");
  return s_->sp.q[s];
}

void Simulation::set_external_torque(SphereId s, const Vec3& torque) {
  check_id(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  s_->sp.t_ext[s] = torque;
  if (!s_->sp.is_active[s] && !torque.isZero(0.0)) s_->rebuild_needed = true;  // a loaded sphere is visited
}

void Simulation::prescribe_angular_velocity(SphereId s, const Vec3& omega) {
  auto& sp = s_->sp;
  check_id(s >= 0 && s < sp.size(), "sphere", s, sp.size());
  if (sp.clump[s] >= 0 || sp.fixed[s])
    throw Error("core.read.153", "sphere " + std::to_string(s) +
                                     " is fixed or part of a clump; prescribe its clump's angular velocity instead");
  release_angular_velocity(s);
  std::size_t k = 0;
  while (k < sp.spin_held.size() && sp.spin_held[k] < s) ++k;
  sp.spin_held.insert(sp.spin_held.begin() + k, s);
  sp.spin_value.insert(sp.spin_value.begin() + k, omega);
  sp.w[s] = sp.w_end[s] = omega;
}

void Simulation::release_angular_velocity(SphereId s) {
  auto& sp = s_->sp;
  check_id(s >= 0 && s < sp.size(), "sphere", s, sp.size());
  for (std::size_t k = 0; k < sp.spin_held.size(); ++k)
    if (sp.spin_held[k] == s) {
      sp.spin_held.erase(sp.spin_held.begin() + k);
      sp.spin_value.erase(sp.spin_value.begin() + k);
      return;
    }
}

void Simulation::set_clump_external_force(ClumpId c, const Vec3& force) {
  check_id(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  s_->cl.f_ext[c] = force;
}
void Simulation::set_clump_external_torque(ClumpId c, const Vec3& torque) {
  check_id(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  s_->cl.t_ext[c] = torque;
}
void Simulation::prescribe_clump_angular_velocity(ClumpId c, const Vec3& omega) {
  auto& cl = s_->cl;
  check_id(c >= 0 && c < cl.size(), "clump", c, cl.size());
  if (cl.fixed[c]) throw Error("core.read.153", "clump " + std::to_string(c) + " is fixed; it does not rotate");
  cl.spin_held[c] = 1;
  cl.spin_value[c] = omega;
  detail::hold_prescribed_spins(*s_);
}
void Simulation::release_clump_angular_velocity(ClumpId c) {
  check_id(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  s_->cl.spin_held[c] = 0;
}

void Simulation::set_hinged_external_torque(HingedBodyId h, double torque_nm) {
  check_id(h >= 0 && h < hinged_body_count(), "hinged body", h, hinged_body_count());
  s_->hinged[h].external_torque = torque_nm;
}
void Simulation::prescribe_hinged_angular_velocity(HingedBodyId h, double rate_rad_s) {
  check_id(h >= 0 && h < hinged_body_count(), "hinged body", h, hinged_body_count());
  auto& hb = s_->hinged[h];
  hb.rate_held = true;
  hb.held_rate = rate_rad_s;
  hb.released = true;
  hb.theta_dot = rate_rad_s;
}
void Simulation::release_hinged_angular_velocity(HingedBodyId h) {
  check_id(h >= 0 && h < hinged_body_count(), "hinged body", h, hinged_body_count());
  s_->hinged[h].rate_held = false;
}

void Simulation::set_time_step(double time_step_s) {
  auto& s = *s_;
  if (!(time_step_s >= 0.0) || !std::isfinite(time_step_s))
    throw Error("core.options.202", "/time_step_s",
                "time_step_s = " + num(time_step_s) + " must be >= 0 (0 = automatic)");
  const SimulationOptions before = s.opt;
  s.opt.time_step_s = time_step_s;
  const double dt = s.dt;
  try {
    detail::choose_time_step(s);
  } catch (...) {
    s.opt = before;
    s.dt = dt;
    throw;
  }
  s.inv_dt = s.dt > 0.0 ? 1.0 / s.dt : 0.0;
}

void Simulation::set_damping(const std::string& damping, double local_damping) {
  auto& s = *s_;
  const auto& model = models::find_model(models::damping_models(), damping, "damping");
  if (!(local_damping >= 0.0 && local_damping < 1.0))
    throw Error("core.options.202", "/local_damping", "local_damping = " + num(local_damping) + " must be in [0, 1)");
  s.damping = model.kind;
  s.opt.damping = damping;
  s.opt.local_damping = local_damping;
}

void Simulation::visit_contacts(const std::function<void(const ContactView&)>& visit) const {
  const auto& s = *s_;
  const auto& sp = s.sp;
  const auto& p = s.pairs;
  const int nm = s.materials;
  auto fill = [&](ContactView& c, const Vec3& force, double friction) {
    const double f_n = force.dot(c.normal);
    c.normal_force = f_n * c.normal;
    c.tangential_force = force - c.normal_force;
    c.sliding = friction > 0.0 && c.tangential_force.norm() >= friction * std::abs(f_n) * (1.0 - 1e-9);
  };
  for (int i = 0; i < sp.size(); ++i)
    for (int k = p.offsets[i]; k < p.offsets[i + 1]; ++k) {
      if (!p.touching[k]) continue;
      ContactView c;
      c.i = i, c.j = p.partner[k];
      const Vec3 d = sp.x[i] - sp.x[c.j];
      c.overlap_m = sp.r[i] + sp.r[c.j] - d.norm();
      c.normal = d.normalized();
      fill(c, p.force[p.rev_slot[k]], s.pair_table[sp.material[i] * nm + sp.material[c.j]].friction);
      visit(c);
    }
  const auto& w = s.wc;
  for (int i = 0; i < sp.size(); ++i)
    for (int k = w.offsets[i]; k < w.offsets[i + 1]; ++k) {
      if (!w.touching[k]) continue;
      const auto& wall = s.walls[w.wall_part[k] / 8];
      const Vec3 x0 = wall.rot.transpose() * (sp.x[i] - wall.pivot - wall.displacement) + wall.pivot;
      detail::WallTouch touch;
      if (!detail::wall_touch(wall.shape, w.wall_part[k] % 8, x0, sp.r[i], touch)) continue;
      ContactView c;
      c.i = i, c.wall = w.wall_part[k] / 8;
      c.overlap_m = sp.r[i] - touch.distance;
      c.normal = wall.rot * touch.normal;
      fill(c, w.force[k], s.pair_table[sp.material[i] * nm + wall.material].friction);
      visit(c);
    }
}

}  // namespace ricecal::core
