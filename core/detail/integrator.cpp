// Time integration: velocity Verlet (kick-drift-kick) for translation and
// for sphere spins; for clumps (non-spherical inertia) the angular momentum
// is kicked by the torque and the free rotation between kicks is the
// symplectic NO_SQUISH splitting (Miller, Eleftheriou, Pattnaik, Ndirango,
// Newns & Martyna 2002, J. Chem. Phys. 116, 8649): exact rotations about the
// principal axes in the order 3(dt/2) 2(dt/2) 1(dt) 2(dt/2) 3(dt/2). Each
// sub-rotation preserves |L| exactly; the energy error stays bounded, O(dt^2).
#include <algorithm>
#include <cmath>
#include <vector>

#include "../models/small_angle.hpp"
#include "parallel.hpp"
#include "rotation_packed.hpp"
#include "state.hpp"

namespace ricecal::core::detail {

namespace {

// Free rotation about body axis k for time tau: the body turns by
// phi = pi_k tau / I_k about e_k, so its body-frame momentum turns by -phi.
// sin/cos of phi and of phi/2 (series at these angles, models/small_angle.hpp)
// give the momentum's turn and the quaternion factor cos(phi/2) + sin(phi/2) e_k
// directly (no AngleAxis, which would take another sin/cos). The five
// sub-rotations are a chain (each angle needs the momentum the last one
// turned), so what is on it is kept short: tau / I_k is divided off the chain,
// and the two series are independent of each other.
void rotate_about(int k, double tau, Quat& q, Vec3& pi, const Vec3& inertia) {
  const double phi = pi[k] * (tau / inertia[k]);
  const models::SinCos full = models::sin_cos(phi), h = models::sin_cos(0.5 * phi);
  const double s = full.s, c = full.c;
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const double pa = pi[a], pb = pi[b];
  pi[a] = c * pa + s * pb;
  pi[b] = -s * pa + c * pb;
  // q <- q (h.c + h.s e_k): w' = c w - s v_k, v' = c v + s (w e_k + v x e_k), (v x e_k) = v_b e_a - v_a e_b
  auto v = q.vec();
  const double w = q.w(), vk = v[k], va = v[a], vb = v[b];
  q.w() = h.c * w - h.s * vk;
  v[k] = h.c * vk + h.s * w;
  v[a] = h.c * va + h.s * vb;
  v[b] = h.c * vb - h.s * va;
}

#if defined(__x86_64__) && defined(__GNUC__)
#define RICECAL_PACKED_ROTATIONS 1
// Compiled for AVX2 (rotate_four_clumps and what it calls are always_inline;
// no FMA). Chosen at run time.
__attribute__((target("avx2"))) void rotate_clumps_avx2(ClumpStore& cl, const int* list, int n, Vec3* pi,
                                                        double dt) {
  for (int m = 0; m < n; m += models::kPackWidth)
    rotate_four_clumps(cl, list + m, std::min(models::kPackWidth, n - m), pi + m, dt);
}
__attribute__((target("avx2"))) void follow_spheres_avx2(SphereStore& sp, const int* ks, int n, const Mat3& rot,
                                                         const Vec3& xc, const Vec3& vc, const Vec3& omega,
                                                         const Vec3& v_end, const Vec3& omega_end) {
  for (int m = 0; m < n; m += models::kPackWidth)
    follow_four_spheres(sp, ks + m, std::min(models::kPackWidth, n - m), rot, xc, vc, omega, v_end, omega_end);
}
#endif
#ifndef RICECAL_PACKED_ROTATIONS
// Without AVX2 the spheres follow one at a time (the packed flag is never set).
inline void follow_spheres_avx2(SphereStore&, const int*, int, const Mat3&, const Vec3&, const Vec3&, const Vec3&,
                               const Vec3&, const Vec3&) {}
#endif

// The clump's spheres follow it: x, v, w, and the velocities predicted at
// the end of the step (v_end, w_end) for the dashpots. `all`: every sphere
// (rebuilds), else only the active ones (the others cannot touch anything
// before the next rebuild). Only the drift moves them: nothing reads a clump
// sphere's v or w between the closing kick and the next drift (the readouts
// compute them from the clump), so the closing kick updates the clump alone.
void update_clump_spheres(State& s, int c, bool all = false, bool packed = false) {
  auto& cl = s.cl;
  auto& sp = s.sp;
  const Mat3 rot = cl.q[c].toRotationMatrix();
  const Vec3 omega = clump_omega(cl, c, rot);
  const double half = 0.5 * s.dt;
  const Vec3 v_end = cl.v[c] + (half / cl.m[c]) * cl.f[c];
  const Vec3 omega_end = rot * (rot.transpose() * (cl.L[c] + half * cl.t[c])).cwiseQuotient(cl.inertia[c]);
  auto one = [&](int k) {
    const Vec3 arm = clump_sphere_motion(cl, c, rot, omega, sp.body_offset[k], sp.x[k], sp.v[k]);
    sp.w[k] = omega;
    sp.v_end[k] = v_end + omega_end.cross(arm);
    sp.w_end[k] = omega_end;
  };
  if ((all || cl.live_offsets.empty()) && packed) {  // every sphere, four consecutive ones at a time
    for (int k0 = cl.first[c]; k0 < cl.first[c] + cl.count[c]; k0 += models::kPackWidth) {
      const int ks[models::kPackWidth] = {k0, k0 + 1, k0 + 2, k0 + 3};
      follow_spheres_avx2(sp, ks, std::min(models::kPackWidth, cl.first[c] + cl.count[c] - k0), rot, cl.x[c], cl.v[c],
                          omega, v_end, omega_end);
    }
  } else if (all || cl.live_offsets.empty()) {
    for (int k = cl.first[c]; k < cl.first[c] + cl.count[c]; ++k) one(k);
  } else if (packed) {
    follow_spheres_avx2(sp, cl.live_sphere.data() + cl.live_offsets[c], cl.live_offsets[c + 1] - cl.live_offsets[c],
                        rot, cl.x[c], cl.v[c], omega, v_end, omega_end);
  } else {
    for (int e = cl.live_offsets[c]; e < cl.live_offsets[c + 1]; ++e) one(cl.live_sphere[e]);
  }
}

// The largest of two squared moves, a NaN kept once seen (a blown-up state is then found by update_neighbours).
inline double sticky_max(double a, double b) { return (b > a || b != b) ? b : a; }

// Angular momentum of a clump held at its prescribed spin: L = R I R^T omega.
void hold_clump_spin(ClumpStore& cl, int c) {
  const Mat3 rot = cl.q[c].toRotationMatrix();
  cl.L[c] = rot * (rot.transpose() * cl.spin_value[c]).cwiseProduct(cl.inertia[c]);
}


}  // namespace

bool cpu_has_avx2();  // contact_pass.cpp

void rotate_free_rigid_body(Quat& q, Vec3& pi, const Vec3& inertia, double dt) {
  rotate_about(2, 0.5 * dt, q, pi, inertia);
  rotate_about(1, 0.5 * dt, q, pi, inertia);
  rotate_about(0, dt, q, pi, inertia);
  rotate_about(1, 0.5 * dt, q, pi, inertia);
  rotate_about(2, 0.5 * dt, q, pi, inertia);
  q.normalize();
}

void refresh_clump_spheres(State& s) {
#ifdef RICECAL_PACKED_ROTATIONS
  const bool packed = s.opt.packed_rotations && cpu_has_avx2();
#else
  const bool packed = false;
#endif
  for_each_index(s.threads, s.cl.size(), [&](int c) {
    if (!s.cl.fixed[c]) update_clump_spheres(s, c, true, packed);
  });
}

void update_wall_poses(State& s) {
  for (auto& w : s.walls) {
    if (w.owner >= 0) {
      const auto& h = s.hinged[w.owner];
      w.pivot = h.body.hinge_point;
      w.rot = Eigen::AngleAxisd(h.theta, h.body.axis).toRotationMatrix();
      w.omega = h.theta_dot * h.body.axis;
      w.rotates = true;
    } else if (w.overridden) {
      w.velocity = w.override_v;
      w.displacement = w.override_d0 + w.override_v * (s.t - w.override_t0);
    } else {
      w.velocity = w.motion.velocity_at(s.t);
      w.displacement = w.motion.displacement_at(s.t);
    }
    w.origin = w.pivot + w.displacement;
    w.reference_world = w.rot * (w.reference - w.pivot) + w.origin;
  }
}

void integrate_first_half(State& s) {
  const double dt = s.dt, half = 0.5 * dt;
  auto& sp = s.sp;
  const int* active = sp.active.data();
  const int n_active = static_cast<int>(sp.active.size());
  // the largest squared move of a sphere since the neighbour rebuild, found
  // here while x is at hand (update_neighbours); clump spheres move with their clump
  const bool lists = static_cast<int>(sp.x_at_build.size()) == sp.size();
  constexpr int kChunk = 2048;
  std::vector<double> chunk_move2((n_active + kChunk - 1) / kChunk, 0.0);
  for_each_chunk(s.threads, n_active, kChunk, [&](int a0, int a1) {
    double move2 = 0.0;
    for (int a = a0; a < a1; ++a) {
      const int i = active[a];
      if (sp.fixed[i]) {
        sp.x[i] += dt * sp.v[i];
        sp.v_end[i] = sp.v[i];
        sp.w_end[i] = sp.w[i];
      } else if (sp.clump[i] < 0) {
        const Vec3 dv = (half * sp.inv_mass[i]) * sp.f[i];
        const Vec3 dw = (half * sp.inv_inertia[i]) * sp.t[i];
        sp.v[i] += dv;
        sp.w[i] += dw;
        sp.x[i] += dt * sp.v[i];
        sp.v_end[i] = sp.v[i] + dv;
        sp.w_end[i] = sp.w[i] + dw;
      } else {
        continue;  // a moving clump's sphere: bounded by its clump's move (update_neighbours)
      }
      if (lists) move2 = sticky_max(move2, (sp.x[i] - sp.x_at_build[i]).squaredNorm());
    }
    chunk_move2[a0 / kChunk] = move2;
  });
  s.max_sphere_move2 = 0.0;
  for (double m : chunk_move2) s.max_sphere_move2 = sticky_max(s.max_sphere_move2, m);
  hold_prescribed_spins(s);
  if (!sp.q.empty())  // free spheres' orientations: the exact rotation by the half-step spin over dt
    for_each_index(s.threads, n_active, [&](int a) {
      const int i = active[a];
      if (sp.clump[i] >= 0) return;
      const double angle = sp.w[i].norm() * dt;
      if (angle > 0.0) sp.q[i] = (Quat(Eigen::AngleAxisd(angle, sp.w[i] / sp.w[i].norm())) * sp.q[i]).normalized();
    });
  auto& cl = s.cl;
  // Chunks of clumps: in each, the kicks and drifts, then the free rotations (four at a time where the CPU
  // has AVX2, rotation_packed.hpp; the same numbers as one at a time), then the spheres follow.
  constexpr int kClumpChunk = 32;
#ifdef RICECAL_PACKED_ROTATIONS
  const bool packed = s.opt.packed_rotations && cpu_has_avx2();
#else
  const bool packed = false;
#endif
  for_each_chunk(s.threads, cl.size(), kClumpChunk, [&](int c0, int c1) {
    int free_list[kClumpChunk] = {};
    Vec3 pi[kClumpChunk];
    int n_free = 0;
    for (int c = c0; c < c1; ++c) {
      if (cl.fixed[c]) {  // its spheres drift by themselves (they are fixed spheres)
        cl.x[c] += dt * cl.v[c];
        continue;
      }
      cl.v[c] += (half / cl.m[c]) * cl.f[c];
      cl.L[c] += half * cl.t[c];
      cl.x[c] += dt * cl.v[c];
      if (cl.spin_held[c]) {  // turns at the prescribed rate, whatever the torque
        const Vec3& omega = cl.spin_value[c];
        if (omega.norm() > 0.0)
          cl.q[c] = (Quat(Eigen::AngleAxisd(omega.norm() * dt, omega.normalized())) * cl.q[c]).normalized();
        hold_clump_spin(cl, c);
      } else {
        pi[n_free] = cl.q[c].conjugate() * cl.L[c];
        free_list[n_free++] = c;
      }
    }
#ifdef RICECAL_PACKED_ROTATIONS
    if (packed) {
      rotate_clumps_avx2(cl, free_list, n_free, pi, dt);
      for (int m = 0; m < n_free; ++m) cl.q[free_list[m]].normalize();  // as rotate_free_rigid_body ends
    }
#endif
    if (!packed)
      for (int m = 0; m < n_free; ++m) rotate_free_rigid_body(cl.q[free_list[m]], pi[m], cl.inertia[free_list[m]], dt);
    for (int m = 0; m < n_free; ++m) cl.L[free_list[m]] = cl.q[free_list[m]] * pi[m];
    for (int c = c0; c < c1; ++c)
      if (!cl.fixed[c]) update_clump_spheres(s, c, false, packed);
  });
  for (auto& h : s.hinged) {
    if (!h.released && s.t + dt >= h.body.release_time_s - 1e-15) {
      h.released = true;
      h.theta_dot = h.body.initial_angular_velocity_rad_s;
    }
    if (!h.released) continue;
    h.theta_dot = h.rate_held ? h.held_rate : h.theta_dot + half * h.alpha;
    h.theta += dt * h.theta_dot;
  }
  s.t += dt;
  ++s.steps;
  update_wall_poses(s);
}

void integrate_second_half(State& s, bool free_spheres_kicked) {
  const double half = 0.5 * s.dt;
  auto& sp = s.sp;
  const int n = free_spheres_kicked ? 0 : sp.size();
  for_each_index(s.threads, n, [&](int i) {
    if (sp.fixed[i] || sp.clump[i] >= 0) return;
    sp.v[i] += (half * sp.inv_mass[i]) * sp.f[i];
    sp.w[i] += (half * sp.inv_inertia[i]) * sp.t[i];
  });
  auto& cl = s.cl;
  for_each_index(s.threads, cl.size(), [&](int c) {
    if (cl.fixed[c]) return;
    cl.v[c] += (half / cl.m[c]) * cl.f[c];
    cl.L[c] += half * cl.t[c];
    if (cl.spin_held[c]) hold_clump_spin(cl, c);
  });
  for (auto& h : s.hinged)
    if (h.released) h.theta_dot = h.rate_held ? h.held_rate : h.theta_dot + half * h.alpha;
  hold_prescribed_spins(s);
}

void hold_prescribed_spins(State& s) {
  auto& sp = s.sp;
  for (std::size_t k = 0; k < sp.spin_held.size(); ++k) {
    const int i = sp.spin_held[k];
    sp.w[i] = sp.w_end[i] = sp.spin_value[k];
  }
  for (int c = 0; c < s.cl.size(); ++c)
    if (s.cl.spin_held[c]) hold_clump_spin(s.cl, c);
  for (auto& h : s.hinged)
    if (h.rate_held) h.theta_dot = h.held_rate;
}

}  // namespace ricecal::core::detail
