#pragma once
// Shear moduli of the perfect particle lattice under a pair potential (Born's
// static elastic constants, homogeneous strain). They say whether the
// arrangement a case starts from can rest: a negative modulus makes the
// lattice unstable to shear, which in a drop is a spontaneous mode-2
// deformation; a positive one makes small deformations elastic, against the
// capillary pressure sigma/R of a fluid (docs/validation.md, "Why the drops
// do not rest").
#include <functional>

namespace mps {

/// The first two derivatives of a pair energy E(r), r in units of l0: all
/// that the Born sum needs, pre-stressed lattice included.
struct PairEnergy {
  std::function<double(double)> first, second;
  double cutoff;  ///< E = 0 beyond it
};

/// Moduli of the square (2D) or simple cubic (3D) lattice of spacing 1, per
/// unit volume (energy units of E per l0^d).
struct ShearModuli {
  double axes;      ///< (C11 - C12)/2: pure shear along the lattice axes
  double diagonal;  ///< C44: pure shear along the diagonals of the x-y plane
};

/// Born sum 1/(2 V) sum_j d^2 E(|F(e) r_j|)/de^2 / 4 for the isochoric pure
/// shear F(e) = diag(1 + e, 1/(1 + e), 1), unrotated or turned by 45 degrees
/// about z (4 G = d^2 W/de^2 for strain energy density W).
ShearModuli lattice_shear_moduli(int dim, const PairEnergy& e);

/// Kondo et al. (2007)'s potential with C from sigma (factor-2 convention of
/// kernels::kondo2007_coefficient): moduli in units of sigma / l0.
ShearModuli kondo2007_lattice_shear_moduli(int dim, double re_over_l0);

}  // namespace mps
