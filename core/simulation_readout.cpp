// Simulation: options checks, read-back of the state, energies, summary.
#include <cmath>
#include <sstream>

#include "detail/state.hpp"
#include "error.hpp"
#include "simulation.hpp"

namespace ricecal::core {

namespace {
void check(bool ok, const char* what, int id, int count) {
  if (!ok)
    throw Error("core.read.150", std::string(what) + " id " + std::to_string(id) + " does not exist (" +
                                     std::to_string(count) + " in the simulation)");
}
}  // namespace

std::vector<std::string> SimulationOptions::validate() const {
  std::vector<std::string> m;
  auto say = [&m](const char* field, double v, const char* rule) {
    std::ostringstream s;
    s << field << " = " << v << " " << rule;
    m.push_back(s.str());
  };
  if (!gravity.allFinite()) m.push_back("gravity must be finite");
  if (!(time_step_s >= 0.0) || !std::isfinite(time_step_s))
    say("time_step_s", time_step_s, "must be >= 0 (0 = automatic)");
  if (!(auto_step_fraction > 0.0 && auto_step_fraction <= 1.0))
    say("auto_step_fraction", auto_step_fraction, "must be in (0, 1]");
  if (!(max_rayleigh_fraction > 0.0 && max_rayleigh_fraction <= 1.0))
    say("max_rayleigh_fraction", max_rayleigh_fraction, "must be in (0, 1]");
  if (!(local_damping >= 0.0 && local_damping < 1.0)) say("local_damping", local_damping, "must be in [0, 1)");
  if (!(epsd_viscous_damping >= 0.0 && epsd_viscous_damping <= 1.0))
    say("epsd_viscous_damping", epsd_viscous_damping, "must be in [0, 1]");
  if (!(skin_m >= 0.0) || !std::isfinite(skin_m)) say("skin_m", skin_m, "must be >= 0 (0 = automatic)");
  if (threads < 0) say("threads", threads, "must be >= 0 (0 = OpenMP default)");
  if (!(impact_speed_m_s >= 0.0) || !std::isfinite(impact_speed_m_s))
    say("impact_speed_m_s", impact_speed_m_s, "must be >= 0 (0 = from the scene)");
  if (!(steps_per_contact >= 5.0) || !std::isfinite(steps_per_contact))
    say("steps_per_contact", steps_per_contact, "must be >= 5 (fewer steps per impact get restitution wrong)");
  if (!(hooke_characteristic_speed_m_s >= 0.0) || !std::isfinite(hooke_characteristic_speed_m_s))
    say("hooke_characteristic_speed_m_s", hooke_characteristic_speed_m_s, "must be >= 0 (0 = the impact speed)");
  if (!(domain_margin_m >= 0.0) || !std::isfinite(domain_margin_m))
    say("domain_margin_m", domain_margin_m, "must be >= 0 (0 = automatic)");
  return m;
}

TimeStepSettings SimulationOptions::time_step_settings() const {
  TimeStepSettings t;
  t.max_rayleigh_fraction = max_rayleigh_fraction;
  t.impact_speed_m_s = impact_speed_m_s;
  t.steps_per_contact = steps_per_contact;
  t.gravity = gravity;
  t.contact_model = contact_model;
  t.bond_model = bond_model;
  t.contact.total_tangential_limit = total_tangential_limit;
  t.contact.clip_tensile_normal = clip_tensile_normal;
  t.contact.characteristic_speed = hooke_characteristic_speed_m_s;
  return t;
}

std::string RunSummary::brief_report() const {
  std::ostringstream s;
  s << steps << " steps of " << time_step_s << " s to t = " << time_s << " s: " << spheres << " spheres, " << clumps
    << " clumps, " << bonds_intact << " intact / " << bonds_broken << " broken bonds, " << contacts << " contacts, "
    << neighbour_rebuilds << " neighbour rebuilds, " << wall_seconds << " s wall time; step governed by "
    << time_step_limit << " (next limit " << time_step_margin << "x)";
  return s.str();
}

int Simulation::sphere_count() const { return s_->sp.size(); }
// A moving clump's spheres are computed from the clump: between neighbour
// rebuilds the engine keeps only the spheres that can touch something current.
namespace {
struct SphereMotion {
  Vec3 x, v, w;
};
SphereMotion sphere_motion(const detail::State& st, SphereId s) {
  const int c = st.sp.clump[s];
  if (c < 0 || st.cl.fixed[c]) return {st.sp.x[s], st.sp.v[s], st.sp.w[s]};
  const Mat3 rot = st.cl.q[c].toRotationMatrix();
  SphereMotion m;
  m.w = detail::clump_omega(st.cl, c, rot);
  detail::clump_sphere_motion(st.cl, c, rot, m.w, st.sp.body_offset[s], m.x, m.v);
  return m;
}
}  // namespace

Vec3 Simulation::position(SphereId s) const {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  return sphere_motion(*s_, s).x;
}
Vec3 Simulation::velocity(SphereId s) const {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  return sphere_motion(*s_, s).v;
}
Vec3 Simulation::angular_velocity(SphereId s) const {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  return sphere_motion(*s_, s).w;
}
Vec3 Simulation::force(SphereId s) const {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  return s_->sp.f[s];
}
Vec3 Simulation::torque(SphereId s) const {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  return s_->sp.t[s];
}
double Simulation::radius(SphereId s) const {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  return s_->sp.r[s];
}
double Simulation::mass(SphereId s) const {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  return s_->sp.mass[s];
}
ClumpId Simulation::clump_of(SphereId s) const {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  return s_->sp.clump[s];
}
void Simulation::set_external_force(SphereId s, const Vec3& force) {
  check(s >= 0 && s < s_->sp.size(), "sphere", s, s_->sp.size());
  s_->sp.f_ext[s] = force;
  if (!s_->sp.is_active[s] && !force.isZero(0.0)) s_->rebuild_needed = true;  // a loaded sphere is visited every step
}

int Simulation::clump_count() const { return s_->cl.size(); }
Vec3 Simulation::clump_position(ClumpId c) const {
  check(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  return s_->cl.x[c];
}
Quat Simulation::clump_orientation(ClumpId c) const {
  check(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  return s_->cl.q[c];
}
Vec3 Simulation::clump_velocity(ClumpId c) const {
  check(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  return s_->cl.v[c];
}
Vec3 Simulation::clump_angular_momentum(ClumpId c) const {
  check(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  return s_->cl.L[c];
}
Vec3 Simulation::clump_force(ClumpId c) const {
  check(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  return s_->cl.f[c];
}
Vec3 Simulation::clump_torque(ClumpId c) const {
  check(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  return s_->cl.t[c];
}
Vec3 Simulation::clump_angular_velocity(ClumpId c) const {
  check(c >= 0 && c < s_->cl.size(), "clump", c, s_->cl.size());
  const Mat3 rot = s_->cl.q[c].toRotationMatrix();
  return rot * (rot.transpose() * s_->cl.L[c]).cwiseQuotient(s_->cl.inertia[c]);
}

int Simulation::bond_count() const { return s_->bonds.size(); }
BondView Simulation::bond(BondId k) const {
  const auto& b = s_->bonds;
  check(k >= 0 && k < b.size(), "bond", k, b.size());
  BondView v;
  v.i = b.i[k], v.j = b.j[k];
  v.intact = b.intact[k];
  v.break_time_s = b.break_time[k];
  v.radius_m = b.section[k].radius;
  const auto& st = b.state[k];
  v.normal_force_n = st.normal_force;
  v.shear_force_n = st.shear_force;
  v.twist_moment_nm = st.twist_moment;
  v.bending_moment_nm = st.bending_moment;
  models::parallel_bond_stresses(b.section[k], st, v.normal_stress_pa, v.shear_stress_pa);
  return v;
}
int Simulation::intact_bond_count() const {
  int n = 0;
  for (auto x : s_->bonds.intact) n += x;
  return n;
}

int Simulation::wall_count() const { return static_cast<int>(s_->walls.size()); }
Vec3 Simulation::wall_force(WallId w) const {
  check(w >= 0 && w < wall_count(), "wall", w, wall_count());
  return s_->walls[w].force;
}
Vec3 Simulation::wall_torque(WallId w) const {
  check(w >= 0 && w < wall_count(), "wall", w, wall_count());
  return s_->walls[w].torque;
}
Vec3 Simulation::wall_displacement(WallId w) const {
  check(w >= 0 && w < wall_count(), "wall", w, wall_count());
  return s_->walls[w].displacement;
}
WallShape Simulation::wall_shape(WallId w) const {
  check(w >= 0 && w < wall_count(), "wall", w, wall_count());
  const auto& wall = s_->walls[w];
  auto place = [&](const Vec3& x0) -> Vec3 { return wall.rot * (x0 - wall.pivot) + wall.pivot + wall.displacement; };
  WallShape shape = wall.shape;
  if (auto* p = std::get_if<Plane>(&shape)) p->point = place(p->point), p->normal = wall.rot * p->normal;
  if (auto* c = std::get_if<Cylinder>(&shape)) c->base = place(c->base), c->axis = wall.rot * c->axis;
  if (auto* b = std::get_if<Box>(&shape)) b->centre = place(b->centre), b->axes = wall.rot * b->axes;
  return shape;
}
void Simulation::set_wall_velocity(WallId w, const Vec3& velocity) {
  check(w >= 0 && w < wall_count(), "wall", w, wall_count());
  auto& wall = s_->walls[w];
  if (wall.owner >= 0)
    throw Error("core.read.151", "wall " + std::to_string(w) + " belongs to a hinged body; its motion is dynamic");
  wall.overridden = true;
  wall.override_t0 = s_->t;
  wall.override_d0 = wall.displacement;
  wall.override_v = velocity;
  wall.velocity = velocity;
}

int Simulation::hinged_body_count() const { return static_cast<int>(s_->hinged.size()); }
double Simulation::hinged_angle(HingedBodyId h) const {
  check(h >= 0 && h < hinged_body_count(), "hinged body", h, hinged_body_count());
  return s_->hinged[h].theta;
}
double Simulation::hinged_angular_velocity(HingedBodyId h) const {
  check(h >= 0 && h < hinged_body_count(), "hinged body", h, hinged_body_count());
  return s_->hinged[h].theta_dot;
}
double Simulation::hinged_contact_torque(HingedBodyId h) const {
  check(h >= 0 && h < hinged_body_count(), "hinged body", h, hinged_body_count());
  return s_->hinged[h].contact_torque;
}

Energies Simulation::energies() const {
  const auto& s = *s_;
  const auto& sp = s.sp;
  Energies e;
  const Vec3 g = s.opt.gravity;
  for (int i = 0; i < sp.size(); ++i) {
    if (sp.clump[i] >= 0 || sp.fixed[i]) continue;
    e.kinetic += 0.5 * sp.mass[i] * sp.v[i].squaredNorm() + 0.5 / sp.inv_inertia[i] * sp.w[i].squaredNorm();
    e.gravitational -= sp.mass[i] * g.dot(sp.x[i]);
  }
  for (int c = 0; c < s.cl.size(); ++c) {
    const Vec3 pi = s.cl.q[c].conjugate() * s.cl.L[c];
    e.kinetic +=
        0.5 * s.cl.m[c] * s.cl.v[c].squaredNorm() + 0.5 * pi.cwiseProduct(pi).cwiseQuotient(s.cl.inertia[c]).sum();
    e.gravitational -= s.cl.m[c] * g.dot(s.cl.x[c]);
  }
  for (const auto& h : s.hinged) {
    e.kinetic += 0.5 * h.inertia * h.theta_dot * h.theta_dot;
    const Vec3 x =
        h.body.hinge_point + Eigen::AngleAxisd(h.theta, h.body.axis) * (h.body.centre_of_mass - h.body.hinge_point);
    e.gravitational -= h.body.mass_kg * g.dot(x);
  }
  e.elastic = detail::elastic_energy(s);
  e.dissipated = s.dissipated;
  return e;
}

int Simulation::contact_count() const {
  int n = 0;
  for (auto t : s_->pairs.touching) n += t;
  for (auto t : s_->wc.touching) n += t;
  return n;
}

RunSummary Simulation::summary() const {
  RunSummary r;
  r.steps = s_->steps;
  r.time_s = s_->t;
  r.time_step_s = s_->dt;
  r.spheres = sphere_count();
  r.clumps = clump_count();
  r.bonds_intact = intact_bond_count();
  r.bonds_broken = bond_count() - r.bonds_intact;
  r.contacts = contact_count();
  r.neighbour_rebuilds = s_->rebuilds;
  r.wall_seconds = s_->wall_seconds;
  r.time_step_limit = s_->step_limit;
  r.time_step_margin = s_->step_margin;
  return r;
}

std::size_t Simulation::bytes_per_sphere() const {
  const auto& s = *s_;
  const std::size_t v3 = sizeof(Vec3);
  const std::size_t n = s.sp.size();
  std::size_t bytes = n * (9 * v3 + 6 * sizeof(double) + 4 * sizeof(int) +
                           2);  // sphere store (+ active list and flag, first reverse owner)
  bytes += s.grid.sorted.size() * sizeof(int) * 2 + s.grid.cell_start.size() * sizeof(int);
  const auto& p = s.pairs;
  bytes += p.partner.size() * (sizeof(int) * 3 + 3 * v3 + 2 * sizeof(double) + 1) + p.rolling.size() * v3 +
           (p.offsets.size() + p.rev_offsets.size()) * sizeof(int);
  const auto& w = s.wc;
  bytes += w.wall_part.size() * (sizeof(int) + 3 * v3 + 1) + w.rolling.size() * v3 + w.offsets.size() * sizeof(int);
  const auto& b = s.bonds;
  bytes += b.i.size() * (2 * sizeof(int) + sizeof(models::ParallelBondSection) + sizeof(models::ParallelBondState) + 1 +
                         sizeof(double) + 3 * v3 + 2 * sizeof(int)) +
           b.sphere_offsets.size() * sizeof(int);
  bytes += s.cl.x.size() * (7 * v3 + sizeof(Quat) + sizeof(double) + 2 * sizeof(int));
  return n > 0 ? bytes / n : 0;
}

}  // namespace ricecal::core
