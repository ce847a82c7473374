#pragma once
// PPE source terms. In the 1/rho-scaled system
//   -(1/rho) <lap p>_i + alpha_c/dt^2 p_i = b_i
// both strategies are one three-coefficient form
//   b_i = 1/(dt^2 n0) [c_acc (n* - 2n^k + n^{k-1}) + c_vel (n^k - n^{k-1}) + c_disp (n* - n0)]
//  - standard (Koshizuka & Oka 1996, eq. 3, relaxed by gamma_r as in the
//    Koshizuka-lab code): (0, 0, gamma_r);
//  - kondo_koshizuka2011 (Kondo & Koshizuka, IJNMF 65 (2011) 638, eq. 4):
//    (1 - beta, beta - gamma, gamma). beta = gamma = 1 is eq. 3 unrelaxed.
// A third strategy takes the velocity divergence as its main term:
//  - tanaka_masunaga2010 (Tanaka & Masunaga, J. Comput. Phys. 229 (2010)
//    4279, the "mixed" source term):
//      b_i = -<div u*>_i / dt + gamma (n^k - n0) / (dt^2 n0).
//    The divergence term asks for the velocity field to be solenoidal and
//    does not see the PND noise of a disordered arrangement; the PND term
//    with a small gamma only keeps the density from drifting. A PND-only
//    source puts that noise, divided by dt^2, into the pressure.
// Two more take the rate of change of the PND, Dn/Dt = -sum_j re/r_ij^3
// (r_ij . u_ij) (kernels/pnd_rate.hpp), in place of its deviation:
//  - khayyer_gotoh2009 (Khayyer & Gotoh, Coastal Eng. 56 (2009) 419, the
//    higher-order source HS): <lap p>_i = -(rho/(n0 dt)) Dn*_i/Dt, so
//      b_i = (Dn*_i/Dt) / (n0 dt),
//    with the velocities u* and positions r* after the explicit step, as the
//    paper's "*" and the OpenMPS implementation (MPS_HS) take them. A
//    compression (Dn/Dt > 0) gives b > 0, a pressure peak, as n* > n0 does in
//    the standard term. No PND deviation enters: nothing pulls a drifted
//    density back, and the PND noise reaches the pressure as 1/dt, not 1/dt^2.
//  - khayyer_gotoh2011 (Khayyer & Gotoh, J. Comput. Phys. 230 (2011) 3093,
//    the error-compensating source ECS) adds, inside the bracket,
//      |e^k| Dn^k/Dt + |Dn^k/Dt| e^k,   e^k = (n^k - n0)/n0,
//    the two dynamic coefficients alpha = |e^k| and beta = |dt/n0 Dn^k/Dt| of
//    the paper, both at the start of the step (r^k, u^k, n^k; OpenMPS
//    ComputeErrorCorrection runs before the explicit step): a drifted PND is
//    pushed back in proportion to how fast the particles move, and where
//    n^k = n0 it is HS.
// Neither has a relaxation coefficient: scheme.relaxation_in leaves them as
// they are.
#include "mps/exec/config.hpp"

namespace mps::kernels {

struct SourceTermCoefficients {
  Real c_acc = 0;
  Real c_vel = 0;
  Real c_disp = 1;
};

MPS_HD inline SourceTermCoefficients standard_source(Real relaxation) {
  return {0, 0, relaxation};
}

MPS_HD inline SourceTermCoefficients kondo_koshizuka2011_source(Real beta, Real gamma) {
  return {Real(1) - beta, beta - gamma, gamma};
}

/// The coefficients of a source term whose relaxation holds in physical time.
/// Each source term above is a discrete damped oscillator for the PND: c_acc
/// weighs its second difference (of order dt^2), c_vel its first difference
/// (of order dt) and c_disp its displacement from n0 (of order 1). Written per
/// step, the oscillator's frequency and damping are fixed fractions of 1/dt,
/// so that a smaller step stiffens it and the PND noise it answers reaches
/// the pressure as 1/dt^2. With dt_ref > 0 the coefficients are the paper's at
/// dt = dt_ref, and below it c_vel scales with dt/dt_ref and c_disp with
/// (dt/dt_ref)^2: the same frequency and damping in seconds. Above dt_ref, and
/// with dt_ref = 0, they stay per step as the papers write them.
MPS_HD inline SourceTermCoefficients in_physical_time(SourceTermCoefficients c, Real dt,
                                                      Real dt_ref) {
  if (dt_ref <= 0 || dt >= dt_ref) return c;
  const Real s = dt / dt_ref;
  c.c_vel *= s;
  c.c_disp *= s * s;
  return c;
}

MPS_HD inline Real source_term(const SourceTermCoefficients& c, Real n_star, Real n_k, Real n_km1,
                               Real n0, Real dt) {
  const Real x = c.c_acc * (n_star - Real(2) * n_k + n_km1) + c.c_vel * (n_k - n_km1) +
                 c.c_disp * (n_star - n0);
  return x / (dt * dt * n0);
}

MPS_HD inline Real tanaka_masunaga2010_source(Real divergence, Real n_k, Real n0, Real dt,
                                              Real gamma) {
  return -divergence / dt + gamma * (n_k - n0) / (dt * dt * n0);
}

/// khayyer_gotoh2009 (HS): rate = Dn*/Dt at r*, u*.
MPS_HD inline Real khayyer_gotoh2009_source(Real rate, Real n0, Real dt) {
  return rate / (n0 * dt);
}

/// khayyer_gotoh2011 (HS + ECS): rate = Dn*/Dt at r*, u*; rate_k = Dn/Dt and
/// n_k = n at the start of the step.
MPS_HD inline Real khayyer_gotoh2011_source(Real rate, Real rate_k, Real n_k, Real n0, Real dt) {
  const Real e = (n_k - n0) / n0;
  const Real ecs = (e < 0 ? -e : e) * rate_k + (rate_k < 0 ? -rate_k : rate_k) * e;
  return (rate + ecs) / (n0 * dt);
}

}  // namespace mps::kernels
