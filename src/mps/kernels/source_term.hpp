#pragma once
// PPE source terms. In the 1/rho-scaled system
//   -(1/rho) <lap p>_i + alpha_c/dt^2 p_i = b_i
// both strategies are one three-coefficient form
//   b_i = 1/(dt^2 n0) [c_acc (n* - 2n^k + n^{k-1}) + c_vel (n^k - n^{k-1}) + c_disp (n* - n0)]
//  - standard (Koshizuka & Oka 1996, eq. 3, relaxed by gamma_r as in the
//    Koshizuka-lab code): (0, 0, gamma_r);
//  - kondo_koshizuka2011 (Kondo & Koshizuka, IJNMF 65 (2011) 638, eq. 4):
//    (1 - beta, beta - gamma, gamma). beta = gamma = 1 is eq. 3 unrelaxed.
#include "mps/exec/config.hpp"

namespace mps::kernels {

struct SourceTermCoefficients {
  Real c_acc = 0;
  Real c_vel = 0;
  Real c_disp = 1;
};

inline SourceTermCoefficients standard_source(Real relaxation) {
  return {0, 0, relaxation};
}

inline SourceTermCoefficients kondo_koshizuka2011_source(Real beta, Real gamma) {
  return {Real(1) - beta, beta - gamma, gamma};
}

MPS_HD inline Real source_term(const SourceTermCoefficients& c, Real n_star, Real n_k, Real n_km1,
                               Real n0, Real dt) {
  const Real x = c.c_acc * (n_star - Real(2) * n_k + n_km1) + c.c_vel * (n_k - n_km1) +
                 c.c_disp * (n_star - n0);
  return x / (dt * dt * n0);
}

}  // namespace mps::kernels
