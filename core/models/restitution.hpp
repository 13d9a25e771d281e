#pragma once
// The damping constant beta of a damped spring contact from the restitution
// coefficient e.
//
// Without clipping, the dashpot gamma = -2 c beta sqrt(S_n m*) gives e
// exactly: for the linear spring (c = 1; Cundall & Strack 1979, LIGGGHTS
// hooke) by the damped oscillator, for Hertz with c = sqrt(5/6) (Tsuji,
// Tanaka & Ishida 1992) because the restitution of that law does not depend on
// the impact speed and the constant was fitted to it:
//   beta = ln e / sqrt(ln^2 e + pi^2).
// When the tensile part of the damped force is clipped (F_n >= 0) the contact
// keeps the impulse the tension would have taken back and e comes out higher
// (Hertz: 0.25 instead of 0.1, 0.55 instead of 0.5). The clipped law's
// restitution is still independent of the speed (the scaling argument holds),
// so beta is found once per e: the dimensionless impact
//   x'' = -max(0, x^p + a(beta) x^q x'),  x(0) = 0, x'(0) = 1
// (Hertz p = 3/2, q = 1/4; linear p = 1, q = 0) integrated by RK4 and beta
// solved for e = -x'(end) by the Illinois method. Results are cached.
namespace ricecal::core::models {

enum class DampedSpring { hertz, linear };

// ln e / sqrt(ln^2 e + pi^2), <= 0.
double restitution_beta(double restitution);

// beta that gives `restitution` with the tensile force clipped; |beta| >= |restitution_beta(e)|.
double clipped_damping_beta(double restitution, DampedSpring law);

// The restitution of the dimensionless impact for a given beta (exposed for tests).
double impact_restitution(double beta, DampedSpring law, bool clip);

}  // namespace ricecal::core::models
