#pragma once
// Everything the time step needs to know about the physics and the scheme.
// Filled from the case file by io/case_reader; plain data, no parsing here.
#include <array>

#include "mps/exec/config.hpp"

namespace mps {

/// PPE source terms, named after their papers.
enum class SourceTerm {
  standard,             ///< Koshizuka & Oka 1996, with relaxation and compressibility
  kondo_koshizuka2011,  ///< Kondo & Koshizuka, IJNMF 65 (2011) 638, eq. (4) of the paper
  tanaka_masunaga2010,  ///< Tanaka & Masunaga, JCP 229 (2010) 4279: velocity divergence + PND
  khayyer_gotoh2009,    ///< Khayyer & Gotoh, Coastal Eng. 56 (2009) 419: higher-order source (HS)
  khayyer_gotoh2011     ///< Khayyer & Gotoh, JCP 230 (2011) 3093: HS + error-compensating (ECS)
};

/// Pressure-gradient models.
enum class Gradient {
  standard,           ///< Koshizuka, Nobe & Oka 1998, minimum-pressure shift (eq. 5)
  iribe_nakaza2011,   ///< Iribe & Nakaza, JSCE B2 67 (2011) 36, corrected gradient (eq. 6)
  khayyer_gotoh2008,  ///< Khayyer & Gotoh, Coastal Eng. J. 50 (2008) 179, CMPS: pairwise
                      ///< antisymmetric, conserves linear momentum
  khayyer_gotoh2008_global_min  ///< CMPS's bracket with one shift for all pairs, the step's
                                ///< lowest pressure: antisymmetric and exact for a linear
                                ///< field on a lattice (docs/validation.md)
};

enum class SurfaceTensionModel {
  none,
  kondo2007,      ///< Kondo, Koshizuka, Suzuki & Takimoto, FEDSM2007, inter-particle potential
  fuerstenau2020  ///< Fuerstenau, Weissenfels & Wriggers, Comput. Mech. 65 (2020): the
                  ///< Young-Laplace pressure sigma kappa as the PPE's free-surface value
};

enum class SurfaceDetection {
  pnd,              ///< n* < beta n0
  pnd_distribution  ///< and the neighbour-distribution check (Khayyer et al. 2009)
};

/// Particle shifting after the pressure correction (kernels/particle_shifting.hpp).
enum class ParticleShifting {
  none,
  skillen2013  ///< Fickian shifting (Lind et al., JCP 231 (2012) 1499) with D = A l0 |u| dt
               ///< (Skillen et al., CMAME 265 (2013) 163)
};

/// What keeps fluid from passing through a wall of particles
/// (kernels/wall_penetration.hpp).
enum class WallPenetration {
  none,      ///< the collision model alone (the Koshizuka-lab code)
  push_back  ///< fluid at the plane of the wall's first layer is put back in front of it
};

/// In what the source term's relaxation coefficients are fixed.
enum class RelaxationClock {
  seconds,  ///< at dt_ref as written, below it the same stiffness in seconds
  steps     ///< per step, as the papers write them, whatever dt is
};

/// The speed whose Courant step is the automatic dt_ref of RelaxationClock::seconds.
enum class RelaxationSpeed {
  extent,  ///< the reference speed of the speed limit: a free fall over the case's largest extent
  fall     ///< a free fall from the fluid's highest point to the case's lowest, along gravity
};

enum class PpeSolver {
  automatic,  ///< cg on one process, petsc on several
  cg,         ///< our PCG (ppe/pcg.hpp), one process
  petsc       ///< PETSc KSP (src/mps/distributed), any number of MPI ranks; MPS_ENABLE_MPI builds
};

enum class Preconditioner {
  none,
  jacobi,    ///< diagonal
  multigrid  ///< one aggregation-multigrid cycle per CG iteration (ppe/multigrid.hpp)
};

/// Type of the multigrid hierarchy and its cycle (ppe::CyclePrecision); the
/// CG around it is in Real either way.
enum class MultigridPrecision { single_precision, double_precision };

enum class OutOfDomain { remove, error };

struct SolverParams {
  int dimension = 2;
  Real particle_spacing = 0.01;  ///< l0 (m)

  // fluid
  Real density = 1000.0;              ///< rho (kg/m^3)
  Real kinematic_viscosity = 1.0e-6;  ///< nu (m^2/s)
  Real surface_tension = 0.0728;      ///< sigma (N/m); used by scheme.surface_tension only
  std::array<Real, 3> gravity{0.0, -9.81, 0.0};

  // scheme
  // The default scheme is the one that holds the pressure still in a moving
  // flow (docs/validation.md, "The default scheme"): the standard source term
  // with gamma_r = 0.07 on dt_ref at the fall speed, the PND on the
  // Laplacian's radius, the neighbour-distribution surface test.
  SourceTerm source_term = SourceTerm::standard;
  Gradient gradient = Gradient::iribe_nakaza2011;
  SurfaceTensionModel surface_tension_model = SurfaceTensionModel::none;
  Real relaxation = 0.07;          ///< gamma_r of the standard source term
  Real compressibility = 0.45e-9;  ///< alpha_c (1/Pa), added to the PPE diagonal
  Real kk_beta = 0.8;              ///< beta of kondo_koshizuka2011 (docs/validation.md study)
  Real kk_gamma = 0.2;             ///< gamma of kondo_koshizuka2011 (docs/validation.md study)
  Real tm_gamma = 0.01;            ///< gamma of the PND term of tanaka_masunaga2010
  /// The lowest pressure the clamp lets through (Pa, <= 0). 0 is the clamp
  /// of Koshizuka & Oka (1996) (or the lowest free-surface value, with
  /// fuerstenau2020); below 0 it bounds the tension like a vapour pressure
  /// relative to the atmosphere, so that the solution is kept where it is
  /// mildly negative.
  Real pressure_floor = 0;
  RelaxationClock relaxation_clock = RelaxationClock::seconds;
  /// dt_ref (s) of RelaxationClock::seconds (kernels::in_physical_time); <= 0:
  /// per step. The case key's 0 ("automatic") is resolved by the app with
  /// automatic_relaxation_time_step (setup/speed_limit.hpp).
  Real relaxation_time_step = 0;
  /// What the automatic relaxation_time_step (0) is the Courant step of.
  RelaxationSpeed relaxation_speed = RelaxationSpeed::fall;
  /// The dt_ref in use: 0 where the relaxation is per step.
  Real relaxation_dt_ref() const {
    return relaxation_clock == RelaxationClock::seconds && relaxation_time_step > 0
               ? relaxation_time_step
               : Real(0);
  }
  Real re_pnd = 3.1;  ///< radii as multiples of l0 (2D values; 3D: dimension_defaults)
  /// Radius of the PND that the free-surface test reads; 0: re_pnd (one PND).
  Real re_surface_test = 0;
  Real re_gradient = 2.1;
  Real re_laplacian = 3.1;
  Real re_surface_tension = 3.2;
  Real surface_threshold = 0.97;  ///< beta of the free-surface test n* < beta n0
  SurfaceDetection surface_detection = SurfaceDetection::pnd_distribution;
  Real distribution_threshold = 0.2;  ///< |sum r_ij w|/(n0 l0)-type threshold, see kernels
  /// pnd_distribution: below min_pnd n0 a particle is on the surface without
  /// the neighbour-distribution check (kernels/free_surface.hpp).
  Real distribution_min_pnd = 0.8;
  Real collision_distance = 0.5;  ///< multiple of l0
  Real collision_restitution = 0.2;
  WallPenetration wall_penetration = WallPenetration::push_back;
  Real contact_angle_deg = 90.0;       ///< fluid-wall potential of kondo2007
  int curvature_smoothing_passes = 1;  ///< fuerstenau2020: averages of kappa along the surface
  Real gradient_det_min = 0.2;         ///< iribe_nakaza2011 falls back below this det
  ParticleShifting particle_shifting = ParticleShifting::none;
  Real shifting_coefficient = 2.0;  ///< A of skillen2013's D = A l0 |u| dt

  // pressure solve
  PpeSolver ppe_solver = PpeSolver::automatic;
  Preconditioner preconditioner = Preconditioner::multigrid;
  MultigridPrecision multigrid_precision = MultigridPrecision::double_precision;
  Real ppe_tolerance = 1.0e-8;  ///< relative residual ||r|| / ||b||
  int ppe_max_iterations = 2000;
  int ppe_max_failures = 5;    ///< consecutive unconverged solves before the run stops
  bool ppe_warm_start = true;  ///< initial guess: the previous step's pressure (else zero)

  // time step
  Real courant = 0.2;
  Real dt_max = 1.0e-3;
  Real dt_min = 1.0e-9;  ///< a dt below this is a collapse: the run stops
  /// m/s; a particle faster than this at the end of a step stops the run
  /// (<= 0: no check). The case key's 0 ("automatic") is resolved by the app
  /// with automatic_speed_limit (setup/speed_limit.hpp) before this is read.
  Real speed_limit = 0;
  Real viscous_number = 0.2;    ///< dt <= c l0^2 / nu
  Real capillary_number = 0.5;  ///< dt <= c sqrt(rho l0^3 / (2 pi sigma))

  // domain: particles leaving it are removed or stop the run
  std::array<Real, 3> domain_min{-1e30, -1e30, -1e30};
  std::array<Real, 3> domain_max{1e30, 1e30, 1e30};
  OutOfDomain out_of_domain = OutOfDomain::remove;

  /// The free-surface test's PND radius, as a multiple of l0.
  Real surface_test_radius() const { return re_surface_test > 0 ? re_surface_test : re_pnd; }

  /// Largest interaction radius in use, as a multiple of l0.
  Real max_radius() const {
    Real r = re_pnd > re_gradient ? re_pnd : re_gradient;
    r = r > surface_test_radius() ? r : surface_test_radius();
    r = r > re_laplacian ? r : re_laplacian;
    if (surface_tension_model != SurfaceTensionModel::none)
      r = r > re_surface_tension ? r : re_surface_tension;
    return r;
  }
};

/// The solver's defaults in `dim` dimensions: the struct's (2D) values with
/// the radii and the surface threshold of 3D, where the cubic lattice has 32
/// neighbours within 2.1 l0, about the square lattice's 28 within 3.1 l0.
/// The case schema's dimension-dependent defaults are these.
inline SolverParams dimension_defaults(int dim) {
  SolverParams s;
  s.dimension = dim;
  if (dim == 3) {
    s.re_pnd = 2.1;
    s.re_laplacian = 2.1;
    s.surface_threshold = 0.98;
  }
  return s;
}

/// Which of the keys that follow the surface-tension model a case names.
struct NamedSchemeKeys {
  bool source_term = false, re_pnd = false, surface_detection = false;
};

/// The defaults that follow the surface-tension model, for the keys a case
/// does not name: each model keeps the scheme it is validated on
/// (docs/validation.md, "The default scheme"). fuerstenau2020 imposes sigma
/// kappa as the free-surface value of the PPE: a PND-deviation source term
/// turns those values into an energy pump at the surface ("The source term
/// under fuerstenau2020"), and it needs a surface one row deep, which the PND
/// test on 2.1 l0 gives; on 3.1 l0 the neighbour-distribution test flags
/// part of the second row too, where sigma kappa does not belong. kondo2007
/// is the paper's model, studied with the paper's scheme:
/// kondo_koshizuka2011 on the PND of 2.1 l0 and the PND test.
inline void apply_surface_tension_defaults(SolverParams& s, NamedSchemeKeys named) {
  if (s.surface_tension_model == SurfaceTensionModel::none) return;
  if (!named.source_term)
    s.source_term = s.surface_tension_model == SurfaceTensionModel::fuerstenau2020
                        ? SourceTerm::tanaka_masunaga2010
                        : SourceTerm::kondo_koshizuka2011;
  if (!named.re_pnd) s.re_pnd = 2.1;
  if (!named.surface_detection) s.surface_detection = SurfaceDetection::pnd;
}

}  // namespace mps
