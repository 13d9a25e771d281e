#pragma once
// Clumps' free rotations four at a time: the NO_SQUISH sub-rotations of
// integrator.cpp (rotate_about) written over the number type and run for four
// clumps side by side in AVX2 registers. A clump's five sub-rotations are a
// dependency chain (each angle needs the momentum the last one turned), so one
// clump at a time leaves the core waiting on the series' latency; four
// independent chains fill it. Each lane does what rotate_about does, in the
// same order, with the same series and the same libm fallback
// (models/small_angle.hpp), and no FMA contraction (lanes.hpp), so a clump's
// orientation and momentum do not depend on the path or the lane.
// The quaternion's normalisation stays with the caller, in the one-clump code
// (Eigen's normalize), so that step is the same code in both paths.
#include "../models/small_angle.hpp"
#include "state.hpp"

namespace ricecal::core::detail {

#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wpsabi"  // Pack by value: all inline, in registers where AVX is enabled (lanes.hpp)

// A body-frame momentum and an orientation (w, x, y, z), one clump's (R = double) or four (R = Pack).
template <class R>
struct FreeRotationOf {
  R pi[3];
  R w, v[3];
};

// rotate_about (integrator.cpp) about body axis K for time tau.
template <int K, class R>
[[gnu::always_inline]] inline void rotate_about_lanes(FreeRotationOf<R>& r, const R& tau, const R* inertia) {
  constexpr int a = (K + 1) % 3, b = (K + 2) % 3;
  const R phi = r.pi[K] * (tau / inertia[K]);
  const models::SinCosOf<R> full = models::sin_cos(phi), h = models::sin_cos(0.5 * phi);
  const R s = full.s, c = full.c;
  const R pa = r.pi[a], pb = r.pi[b];
  r.pi[a] = c * pa + s * pb;
  r.pi[b] = -s * pa + c * pb;
  const R w = r.w, vk = r.v[K], va = r.v[a], vb = r.v[b];
  r.w = h.c * w - h.s * vk;
  r.v[K] = h.c * vk + h.s * w;
  r.v[a] = h.c * va + h.s * vb;
  r.v[b] = h.c * vb - h.s * va;
}

// The five sub-rotations of rotate_free_rigid_body (integrator.cpp) without the normalisation.
template <class R>
[[gnu::always_inline]] inline void rotate_free_lanes(FreeRotationOf<R>& r, const R* inertia, double dt) {
  const R half(0.5 * dt), full(dt);
  rotate_about_lanes<2>(r, half, inertia);
  rotate_about_lanes<1>(r, half, inertia);
  rotate_about_lanes<0>(r, full, inertia);
  rotate_about_lanes<1>(r, half, inertia);
  rotate_about_lanes<2>(r, half, inertia);
}

template <typename Lane>
[[gnu::always_inline]] inline models::Pack rotation_pack(Lane&& lane) {
  return models::Pack(models::Double4{lane(0), lane(1), lane(2), lane(3)});
}

// Clumps list[0 .. count), count <= 4 (unused lanes repeat the first): q[c]
// turned (not yet normalised) and pi[m] (the body-frame momentum of list[m])
// turned with it.
[[gnu::always_inline]] inline void rotate_four_clumps(ClumpStore& cl, const int* list, int count, Vec3* pi,
                                                     double dt) {
  using models::Pack;
  int C[models::kPackWidth], M[models::kPackWidth];
  for (int l = 0; l < models::kPackWidth; ++l) M[l] = l < count ? l : 0, C[l] = list[M[l]];
  FreeRotationOf<Pack> r;
  Pack inertia[3];
  for (int k = 0; k < 3; ++k) {
    r.pi[k] = rotation_pack([&](int l) { return pi[M[l]][k]; });
    r.v[k] = rotation_pack([&](int l) { return cl.q[C[l]].vec()[k]; });
    inertia[k] = rotation_pack([&](int l) { return cl.inertia[C[l]][k]; });
  }
  r.w = rotation_pack([&](int l) { return cl.q[C[l]].w(); });
  rotate_free_lanes(r, inertia, dt);
  for (int l = 0; l < count; ++l) {
    Quat& q = cl.q[C[l]];
    q.w() = r.w.lane(l);
    for (int k = 0; k < 3; ++k) q.vec()[k] = r.v[k].lane(l), pi[M[l]][k] = r.pi[k].lane(l);
  }
}
// The spheres ks[0 .. count) of clump c, count <= 4 (unused lanes repeat the
// first), follow it as update_clump_spheres (integrator.cpp) moves them one at
// a time: arm = rot offset (the sums in turn_offset's order, state.hpp),
// x = x_c + arm, v = v_c + omega x arm, w = omega, v_end = v_end_c + omega_end x arm,
// w_end = omega_end.
[[gnu::always_inline]] inline void follow_four_spheres(SphereStore& sp, const int* ks, int count, const Mat3& rot,
                                                      const Vec3& xc, const Vec3& vc, const Vec3& omega,
                                                      const Vec3& v_end, const Vec3& omega_end) {
  using models::Pack;
  using models::V3;
  int K[models::kPackWidth];
  for (int l = 0; l < models::kPackWidth; ++l) K[l] = ks[l < count ? l : 0];
  const V3<Pack> o{rotation_pack([&](int l) { return sp.body_offset[K[l]].x(); }),
                   rotation_pack([&](int l) { return sp.body_offset[K[l]].y(); }),
                   rotation_pack([&](int l) { return sp.body_offset[K[l]].z(); })};
  const V3<Pack> arm{(Pack(rot(0, 0)) * o.x + Pack(rot(0, 1)) * o.y) + Pack(rot(0, 2)) * o.z,
                     (Pack(rot(1, 0)) * o.x + Pack(rot(1, 1)) * o.y) + Pack(rot(1, 2)) * o.z,
                     Pack(rot(2, 0)) * o.x + (Pack(rot(2, 1)) * o.y + Pack(rot(2, 2)) * o.z)};
  const V3<Pack> w{Pack(omega.x()), Pack(omega.y()), Pack(omega.z())};
  const V3<Pack> we{Pack(omega_end.x()), Pack(omega_end.y()), Pack(omega_end.z())};
  const V3<Pack> x = V3<Pack>{Pack(xc.x()), Pack(xc.y()), Pack(xc.z())} + arm;
  const V3<Pack> v = V3<Pack>{Pack(vc.x()), Pack(vc.y()), Pack(vc.z())} + cross(w, arm);
  const V3<Pack> ve = V3<Pack>{Pack(v_end.x()), Pack(v_end.y()), Pack(v_end.z())} + cross(we, arm);
  for (int l = 0; l < count; ++l) {
    const int k = K[l];
    sp.x[k] = Vec3(x.x.lane(l), x.y.lane(l), x.z.lane(l));
    sp.v[k] = Vec3(v.x.lane(l), v.y.lane(l), v.z.lane(l));
    sp.w[k] = omega;
    sp.v_end[k] = Vec3(ve.x.lane(l), ve.y.lane(l), ve.z.lane(l));
    sp.w_end[k] = omega_end;
  }
}
#pragma GCC diagnostic pop

}  // namespace ricecal::core::detail
