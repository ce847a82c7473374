#include "mps/io/case_schema.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "mps/io/toml_values.hpp"

namespace mps::io {
namespace {

using P = Param<Case>;

std::vector<P> simulation_params() {
  return {
      integer<Case>("simulation.dimension", MPS_FIELD(solver.dimension), "",
                    "spatial dimension; array-valued keys then have this many entries")
          .req()
          .allowed({"2", "3"}),
      real<Case>("simulation.particle_spacing", MPS_FIELD(solver.particle_spacing), "m",
                 "initial particle spacing l0; radii are multiples of it")
          .req()
          .gt(0),
      text<Case>("simulation.name", MPS_FIELD(name), "name of the run in logs and summary.json")
          .default_text("the case file's stem"),
      real<Case>("simulation.start_time", MPS_FIELD(start_time), "s", "simulated start time").ge(0),
      real<Case>("simulation.end_time", MPS_FIELD(end_time), "s",
                 "simulated end time; must exceed start_time")
          .gt(0),
      real<Case>("simulation.output_interval", MPS_FIELD(output_interval), "s",
                 "simulated time between VTU frames")
          .gt(0),
      integer<Case>("simulation.max_steps", MPS_FIELD(max_steps), "",
                    "stop after this many steps; -1: no limit")
          .ge(-1),
      integer<Case>("simulation.max_particles", MPS_FIELD(geometry.max_particles), "",
                    "a geometry that would create more particles is refused before anything "
                    "is allocated")
          .ge(1)
          .le(2000000000),
      real<Case>("simulation.dt_max", MPS_FIELD(solver.dt_max), "s", "largest time step").gt(0),
      real<Case>("simulation.dt_min", MPS_FIELD(solver.dt_min), "s",
                 "a time step below this is a collapse and stops the run")
          .gt(0),
      real<Case>("simulation.speed_limit", MPS_FIELD(solver.speed_limit), "m/s",
                 "a particle faster than this stops the run (exit 3); 0: automatic, 20 times "
                 "the fastest speed the case's gravity, initial velocities and surface tension "
                 "explain (docs/robustness.md)")
          .ge(0),
      real<Case>("simulation.courant", MPS_FIELD(solver.courant), "",
                 "Courant number: dt <= c l0 / max speed")
          .gt(0)
          .le(1),
      real<Case>("simulation.viscous_number", MPS_FIELD(solver.viscous_number), "",
                 "viscous limit: dt <= c l0^2 / nu")
          .gt(0),
      real<Case>("simulation.capillary_number", MPS_FIELD(solver.capillary_number), "",
                 "capillary limit: dt <= c sqrt(rho l0^3 / (2 pi sigma))")
          .gt(0),
      point<Case>("simulation.domain_min", MPS_FIELD(solver.domain_min), "m",
                  "lower corner of the domain; particles outside it leave the run"),
      point<Case>("simulation.domain_max", MPS_FIELD(solver.domain_max), "m",
                  "upper corner of the domain"),
      choice<Case, OutOfDomain>("simulation.out_of_domain", MPS_FIELD(solver.out_of_domain),
                                {{"remove", OutOfDomain::remove}, {"error", OutOfDomain::error}},
                                "what a particle leaving the domain does: removed, or the run "
                                "stops"),
      text_list<Case>("simulation.symmetry_planes", MPS_FIELD(symmetry.planes), {"x", "y", "z"},
                      "mirror-symmetry planes, by their normal axis: the run keeps the part "
                      "of the geometry with x_a >= symmetry_point_a for each, and mirror "
                      "images of the particles near a plane stand in for the other side "
                      "(one process, host backend; docs/milk_crown.md)"),
      point<Case>("simulation.symmetry_point", MPS_FIELD(symmetry.point), "m",
                  "a point on every symmetry plane"),
  };
}

std::vector<P> fluid_and_physics_params() {
  return {
      real<Case>("fluid.density", MPS_FIELD(solver.density), "kg/m^3", "density rho").gt(0),
      real<Case>("fluid.kinematic_viscosity", MPS_FIELD(solver.kinematic_viscosity), "m^2/s",
                 "kinematic viscosity nu")
          .ge(0),
      real<Case>("fluid.surface_tension", MPS_FIELD(solver.surface_tension), "N/m",
                 "surface tension coefficient sigma (used by scheme.surface_tension)")
          .ge(0),
      point<Case>("physics.gravity", MPS_FIELD(solver.gravity), "m/s^2",
                  "gravitational acceleration; y is the vertical axis in 2D and 3D")
          .by_dimension([](int dim) {
            return dim == 3 ? Value(std::vector<double>{0.0, -9.81, 0.0})
                            : Value(std::vector<double>{0.0, -9.81});
          }),
  };
}

std::vector<P> scheme_params() {
  return {
      choice<Case, SourceTerm>(
          "scheme.source_term", MPS_FIELD(solver.source_term),
          {{"standard", SourceTerm::standard},
           {"kondo_koshizuka2011", SourceTerm::kondo_koshizuka2011},
           {"tanaka_masunaga2010", SourceTerm::tanaka_masunaga2010},
           {"khayyer_gotoh2009", SourceTerm::khayyer_gotoh2009},
           {"khayyer_gotoh2011", SourceTerm::khayyer_gotoh2011}},
          "PPE source term: PND deviation (Koshizuka & Oka 1996), Kondo & Koshizuka 2011, "
          "velocity divergence with a PND relaxation (Tanaka & Masunaga 2010), the rate of "
          "change of the PND (Khayyer & Gotoh 2009, HS), or HS with the error-compensating "
          "terms (Khayyer & Gotoh 2011, ECS); the default is tanaka_masunaga2010 with "
          "scheme.surface_tension = fuerstenau2020 and kondo_koshizuka2011 with kondo2007"),
      choice<Case, Gradient>(
          "scheme.gradient", MPS_FIELD(solver.gradient),
          {{"standard", Gradient::standard},
           {"iribe_nakaza2011", Gradient::iribe_nakaza2011},
           {"khayyer_gotoh2008", Gradient::khayyer_gotoh2008},
           {"khayyer_gotoh2008_global_min", Gradient::khayyer_gotoh2008_global_min}},
          "pressure gradient: minimum-pressure standard, Iribe & Nakaza 2011 corrected, the "
          "CMPS gradient of Khayyer & Gotoh 2008 (antisymmetric pair forces: conserves linear "
          "momentum, but a linear field has no gradient in it; docs/validation.md), or CMPS's "
          "bracket with the step's lowest pressure as the one shift of every pair "
          "(antisymmetric too, and exact for a linear field on a lattice)"),
      choice<Case, SurfaceTensionModel>(
          "scheme.surface_tension", MPS_FIELD(solver.surface_tension_model),
          {{"none", SurfaceTensionModel::none},
           {"kondo2007", SurfaceTensionModel::kondo2007},
           {"fuerstenau2020", SurfaceTensionModel::fuerstenau2020}},
          "surface-tension model: the inter-particle potential of Kondo et al. 2007, or the "
          "Young-Laplace pressure sigma kappa as the free-surface value of the PPE "
          "(Fuerstenau, Weissenfels & Wriggers 2020), kappa from the particles "
          "(docs/validation.md, curvature)"),
      choice<Case, SurfaceDetection>(
          "scheme.surface_detection", MPS_FIELD(solver.surface_detection),
          {{"pnd", SurfaceDetection::pnd},
           {"pnd_distribution", SurfaceDetection::pnd_distribution}},
          "free-surface test: PND only, or PND and neighbour distribution (Khayyer, Gotoh & "
          "Shao 2009); with a surface-tension model the default is pnd"),
      real<Case>("scheme.relaxation", MPS_FIELD(solver.relaxation), "",
                 "relaxation coefficient gamma_r of the standard source term")
          .ge(0)
          .le(1),
      real<Case>("scheme.compressibility", MPS_FIELD(solver.compressibility), "1/Pa",
                 "artificial compressibility alpha_c added to the PPE diagonal")
          .ge(0),
      real<Case>("scheme.kk_beta", MPS_FIELD(solver.kk_beta), "",
                 "beta of the kondo_koshizuka2011 source term (alias: beta)")
          .ge(0)
          .alias("beta"),
      real<Case>("scheme.kk_gamma", MPS_FIELD(solver.kk_gamma), "",
                 "gamma of the kondo_koshizuka2011 source term (alias: gamma)")
          .ge(0)
          .alias("gamma"),
      real<Case>("scheme.tm_gamma", MPS_FIELD(solver.tm_gamma), "",
                 "gamma of the PND term of the tanaka_masunaga2010 source term")
          .ge(0)
          .le(1),
      choice<Case, ParticleShifting>(
          "scheme.particle_shifting", MPS_FIELD(solver.particle_shifting),
          {{"none", ParticleShifting::none}, {"skillen2013", ParticleShifting::skillen2013}},
          "particle shifting after the pressure correction: none, or Fickian shifting down the "
          "gradient of the particle concentration (Lind et al. 2012) with the diffusion "
          "coefficient D = A l0 |u| dt of Skillen et al. 2013, tangential only at the free "
          "surface (docs/validation.md, particle shifting)"),
      real<Case>("scheme.shifting_coefficient", MPS_FIELD(solver.shifting_coefficient), "",
                 "A of skillen2013's D = A l0 |u| dt (bounded by 0.5 l0^2)")
          .ge(0),
      real<Case>("scheme.pressure_floor", MPS_FIELD(solver.pressure_floor), "Pa",
                 "negative pressure solutions are raised to this; 0: the clamp at 0 (Koshizuka & "
                 "Oka 1996); below 0 a vapour-pressure-like bound on the tension")
          .le(0),
      choice<Case, RelaxationClock>(
          "scheme.relaxation_in", MPS_FIELD(solver.relaxation_clock),
          {{"seconds", RelaxationClock::seconds}, {"steps", RelaxationClock::steps}},
          "what the source term's relaxation coefficients (relaxation, kk_beta, kk_gamma, "
          "tm_gamma) are fixed in: steps, as the papers write them (their stiffness grows as "
          "1/dt^2 when dt shrinks), or seconds: as written at dt = relaxation_time_step, and "
          "below it the velocity coefficient x dt/dt_ref and the PND-deviation coefficient x "
          "(dt/dt_ref)^2 (docs/validation.md, pressure noise)"),
      real<Case>("scheme.relaxation_time_step", MPS_FIELD(solver.relaxation_time_step), "s",
                 "dt_ref of relaxation_in = seconds; 0: automatic, the Courant step at the "
                 "speed relaxation_speed names, courant l0 / that speed")
          .ge(0),
      choice<Case, RelaxationSpeed>(
          "scheme.relaxation_speed", MPS_FIELD(solver.relaxation_speed),
          {{"extent", RelaxationSpeed::extent}, {"fall", RelaxationSpeed::fall}},
          "the speed of the automatic relaxation_time_step: extent, the reference speed of the "
          "speed limit (a free fall over the case's largest extent, docs/robustness.md), or "
          "fall, a free fall from the fluid's highest point to the case's lowest along gravity "
          "(both at least the initial and the capillary speeds; docs/validation.md, pressure "
          "noise)"),
      real<Case>("scheme.re_pnd", MPS_FIELD(solver.re_pnd), "l0",
                 "radius of the particle number density (of the source terms, the free-surface "
                 "test and particle shifting); 2.1 with a surface-tension model")
          .gt(1)
          .by_dimension([](int dim) { return Value(dimension_defaults(dim).re_pnd); }),
      real<Case>("scheme.re_surface_test", MPS_FIELD(solver.re_surface_test), "l0",
                 "radius of the PND that the free-surface test compares with surface_threshold "
                 "n0 (and of the neighbour-distribution sum); 0: re_pnd, one PND for the test "
                 "and the source term")
          .ge(0),
      real<Case>("scheme.re_gradient", MPS_FIELD(solver.re_gradient), "l0",
                 "radius of the pressure gradient")
          .gt(1),
      real<Case>("scheme.re_laplacian", MPS_FIELD(solver.re_laplacian), "l0",
                 "radius of the Laplacian (viscosity and PPE)")
          .gt(1)
          .by_dimension([](int dim) { return Value(dimension_defaults(dim).re_laplacian); }),
      real<Case>("scheme.re_surface_tension", MPS_FIELD(solver.re_surface_tension), "l0",
                 "radius of the surface-tension model: kondo2007's potential (the log prints the "
                 "lattice shear moduli it gives, negative at 3.2 l0: docs/validation.md), or "
                 "the colour kernel of fuerstenau2020's curvature")
          .gt(1),
      integer<Case>("scheme.curvature_smoothing_passes",
                    MPS_FIELD(solver.curvature_smoothing_passes), "",
                    "fuerstenau2020: passes of a weighted average of the curvature over "
                    "surface neighbours within re_surface_tension")
          .ge(0)
          .le(64),
      real<Case>("scheme.surface_threshold", MPS_FIELD(solver.surface_threshold), "",
                 "beta of the free-surface test n* < beta n0")
          .gt(0)
          .lt(1)
          .by_dimension([](int dim) { return Value(dimension_defaults(dim).surface_threshold); }),
      real<Case>("scheme.distribution_threshold", MPS_FIELD(solver.distribution_threshold), "",
                 "threshold of the neighbour-distribution test (pnd_distribution)")
          .gt(0),
      real<Case>("scheme.distribution_min_pnd", MPS_FIELD(solver.distribution_min_pnd), "",
                 "pnd_distribution: a particle with n* below this times n0 is a surface particle "
                 "without the neighbour-distribution check (an isolated particle, a pair, a thin "
                 "sheet: balanced offsets, missing neighbourhood); 0: the check decides for every "
                 "particle below surface_threshold")
          .ge(0)
          .lt(1),
      real<Case>("scheme.collision_distance", MPS_FIELD(solver.collision_distance), "l0",
                 "particles closer than this collide")
          .ge(0)
          .lt(1),
      real<Case>("scheme.collision_restitution", MPS_FIELD(solver.collision_restitution), "",
                 "coefficient of restitution of collisions")
          .ge(0)
          .le(1),
      choice<Case, WallPenetration>(
          "scheme.wall_penetration", MPS_FIELD(solver.wall_penetration),
          {{"push_back", WallPenetration::push_back}, {"none", WallPenetration::none}},
          "what keeps fluid from threading the gaps of a wall's particle lattice: push_back "
          "puts a fluid particle that reached the plane of the wall's first layer back in front "
          "of it at the collision distance and reflects its velocity into the wall with the "
          "collision restitution (stats.csv wall_penetrations counts them); none leaves it to "
          "the collision model (docs/validation.md, \"Fluid through walls\")"),
      real<Case>("scheme.contact_angle", MPS_FIELD(solver.contact_angle_deg), "degree",
                 "static contact angle: of the kondo2007 fluid-wall potential, or of "
                 "fuerstenau2020's surface normal next to a wall (the wall adhesion of Brackbill, "
                 "Kothe & Zemach 1992)")
          .ge(0)
          .le(180),
      real<Case>("scheme.gradient_det_min", MPS_FIELD(solver.gradient_det_min), "",
                 "iribe_nakaza2011 falls back to the standard gradient below this "
                 "determinant")
          .ge(0),
  };
}

std::vector<P> ppe_params() {
  return {
      choice<Case, PpeSolver>(
          "ppe.solver", MPS_FIELD(solver.ppe_solver),
          {{"auto", PpeSolver::automatic}, {"cg", PpeSolver::cg}, {"petsc", PpeSolver::petsc}},
          "linear solver of the PPE: cg (our preconditioned CG, one process), petsc (PETSc's "
          "KSP with ppe.petsc_options, any number of MPI ranks; builds with MPS_ENABLE_MPI), "
          "auto (cg on one process, petsc on several)"),
      text<Case>("ppe.petsc_options", MPS_FIELD(distributed.petsc_options),
                 "PETSc options of the solve with ppe.solver = petsc, as on PETSc's command line "
                 "(ppe.preconditioner does not apply to it); the default is CG with hypre's "
                 "BoomerAMG, smoothed symmetrically"),
      choice<Case, Preconditioner>(
          "ppe.preconditioner", MPS_FIELD(solver.preconditioner),
          {{"none", Preconditioner::none},
           {"jacobi", Preconditioner::jacobi},
           {"multigrid", Preconditioner::multigrid}},
          "preconditioner of the PPE solver: jacobi (diagonal), or multigrid (one cycle of "
          "aggregation multigrid per CG iteration, aggregates from the particles' cells: fewer "
          "iterations, growing far slower with the resolution; see docs/performance.md)"),
      choice<Case, MultigridPrecision>(
          "ppe.multigrid_precision", MPS_FIELD(solver.multigrid_precision),
          {{"single", MultigridPrecision::single_precision},
           {"double", MultigridPrecision::double_precision}},
          "arithmetic of the multigrid cycle and its coarse matrices: double, or single "
          "(float: the cycle reads about a third fewer bytes, 8-10 % off a 1 M-particle step); "
          "the CG around it, and so the tolerance the solution meets, stays in double "
          "(docs/performance.md)"),
      real<Case>("ppe.tolerance", MPS_FIELD(solver.ppe_tolerance), "",
                 "relative residual ||r|| / ||b|| at which the solve stops")
          .gt(0)
          .lt(1),
      integer<Case>("ppe.max_iterations", MPS_FIELD(solver.ppe_max_iterations), "",
                    "iteration limit of one solve")
          .ge(1),
      integer<Case>("ppe.max_failures", MPS_FIELD(solver.ppe_max_failures), "",
                    "consecutive unconverged solves before the run stops")
          .ge(1),
      boolean<Case>("ppe.warm_start", MPS_FIELD(solver.ppe_warm_start),
                    "start each solve from the previous pressure (else from zero)"),
  };
}

std::vector<P> decomposition_params() {
  return {
      real<Case>("decomposition.max_imbalance", MPS_FIELD(distributed.max_imbalance), "",
                 "with several MPI ranks, the decomposition is rebuilt when the fullest rank "
                 "holds more than (1 + this) times the mean number of particles")
          .gt(0),
  };
}

std::vector<P> output_params() {
  return {
      text<Case>("output.directory", MPS_FIELD(output.directory),
                 "output directory (mps run --out overrides it)"),
      text_list<Case>("output.fields", MPS_FIELD(output.fields),
                      {"velocity", "pressure", "pnd", "kind", "free_surface", "id"},
                      "point arrays written to each VTU frame"),
      choice<Case, VtuEncoding>("output.format", MPS_FIELD(output.encoding),
                                {{"binary", VtuEncoding::binary}, {"ascii", VtuEncoding::ascii}},
                                "VTU encoding: appended raw binary or ascii"),
      real<Case>("output.checkpoint_interval", MPS_FIELD(output.checkpoint_interval), "s",
                 "simulated time between checkpoints; 0: none")
          .ge(0),
      integer<Case>("output.progress_interval", MPS_FIELD(output.progress_interval_s), "s",
                    "wall-clock seconds between progress lines")
          .ge(0),
      real<Case>("output.probe_interval", MPS_FIELD(output.probe_interval), "s",
                 "simulated time between rows of probes.csv ([[output.pressure_probe]]); 0: "
                 "every step")
          .ge(0),
  };
}

/// "must be > min = [..] in every component" when min < max fails somewhere.
std::optional<Issue> check_min_max(const Point3& lo, const Point3& hi, int dim,
                                   const std::string& min_key, const std::string& max_key) {
  for (int d = 0; d < dim; ++d)
    if (!(lo[d] < hi[d]))
      return Issue{max_key, fmt::format("must exceed {} = {} in every component", min_key,
                                        format_value(Value(to_doubles(lo, dim))))};
  return std::nullopt;
}

std::vector<Group> geometry_groups() {
  std::vector<Group> g;
  g.push_back(make_group<FluidBox>(
      "geometry.fluid_box", "a box of fluid, filled on the lattice (k + 1/2) l0",
      MPS_FIELD(geometry.fluid_boxes),
      {point<FluidBox>("min", MPS_FIELD(min), "m", "lower corner").req(),
       point<FluidBox>("max", MPS_FIELD(max), "m", "upper corner").req(),
       point<FluidBox>("velocity", MPS_FIELD(velocity), "m/s", "initial velocity")},
      [](const FluidBox& b, int dim) { return check_min_max(b.min, b.max, dim, "min", "max"); }));
  g.push_back(make_group<FluidSphere>(
      "geometry.fluid_sphere", "a sphere (3D) or circle (2D) of fluid",
      MPS_FIELD(geometry.fluid_spheres),
      {point<FluidSphere>("center", MPS_FIELD(center), "m", "centre").req(),
       real<FluidSphere>("radius", MPS_FIELD(radius), "m", "radius").req().gt(0),
       point<FluidSphere>("velocity", MPS_FIELD(velocity), "m/s", "initial velocity"),
       point<FluidSphere>("semi_axes", MPS_FIELD(semi_axes), "m",
                          "semi-axes along x, y (, z) of an ellipse (2D) or ellipsoid (3D) on "
                          "the same lattice; all 0: the circle/sphere. When given, every entry "
                          "must be > 0 and radius must equal the largest")},
      [](const FluidSphere& sp, int dim) -> std::optional<Issue> {
        bool any = false, all = true;
        Real amax = 0;
        for (int d = 0; d < dim; ++d) {
          any = any || sp.semi_axes[d] != 0;
          all = all && sp.semi_axes[d] > 0;
          amax = std::max(amax, sp.semi_axes[d]);
        }
        if (!any) return std::nullopt;
        if (!all) return Issue{"semi_axes", "must all be > 0 (or all 0 for a sphere)"};
        if (std::abs(amax - sp.radius) > Real(1e-9) * sp.radius)
          return Issue{"radius", fmt::format("must equal the largest of semi_axes ({})",
                                             static_cast<double>(amax))};
        return std::nullopt;
      }));
  g.push_back(make_group<Container>(
      "geometry.container", "a container whose inner faces are min and max",
      MPS_FIELD(geometry.containers),
      {point<Container>("min", MPS_FIELD(min), "m", "lower inner corner").req(),
       point<Container>("max", MPS_FIELD(max), "m", "upper inner corner").req(),
       integer<Container>("wall_layers", MPS_FIELD(wall_layers), "", "layers of wall particles")
           .ge(1),
       integer<Container>("dummy_layers", MPS_FIELD(dummy_layers), "",
                          "layers of dummy particles outside the wall; -1: enough for the "
                          "largest radius")
           .ge(-1),
       boolean<Container>("open_top", MPS_FIELD(open_top),
                          "no wall at the top (the max-y side; y is vertical)")},
      [](const Container& c, int dim) { return check_min_max(c.min, c.max, dim, "min", "max"); }));
  g.push_back(make_group<WallBox>(
      "geometry.wall_box", "a solid block of wall particles wrapped in dummy layers",
      MPS_FIELD(geometry.wall_boxes),
      {point<WallBox>("min", MPS_FIELD(min), "m", "lower corner").req(),
       point<WallBox>("max", MPS_FIELD(max), "m", "upper corner").req(),
       boolean<WallBox>("dummy", MPS_FIELD(dummy), "every particle a dummy (a plain PND filler)")},
      [](const WallBox& b, int dim) { return check_min_max(b.min, b.max, dim, "min", "max"); }));
  g.push_back(make_group<PressureProbe>(
      "output.pressure_probe",
      "a pressure sensor written to probes.csv: the mean over its face of the pressure "
      "interpolated (weight re/r - 1 over fluid and wall particles, dummies aside) at points "
      "at most l0/4 apart on the face",
      MPS_FIELD(output.probes),
      {text<PressureProbe>("name", MPS_FIELD(name), "column name in probes.csv"),
       point<PressureProbe>("min", MPS_FIELD(min), "m", "lower corner of the face").req(),
       point<PressureProbe>("max", MPS_FIELD(max), "m",
                            "upper corner of the face; equal to min along the wall's normal")
           .req(),
       real<PressureProbe>("radius", MPS_FIELD(radius), "", "interpolation radius in l0").gt(0)},
      [](const PressureProbe& p, int dim) -> std::optional<Issue> {
        for (int d = 0; d < dim; ++d)
          if (!(p.min[d] <= p.max[d]))
            return Issue{"max", "must not be below min in any component"};
        if (p.name.empty() || p.name.find_first_of(",\"\n") != std::string::npos)
          return Issue{"name", "must be non-empty, without commas, quotes or newlines"};
        return std::nullopt;
      }));
  return g;
}

std::vector<Check<Case>> case_checks() {
  return {
      [](const Case& c, int) -> std::optional<Issue> {
        if (c.end_time > c.start_time) return std::nullopt;
        return Issue{"simulation.end_time", fmt::format("must exceed simulation.start_time = {}",
                                                        format_value(Value(double(c.start_time))))};
      },
      [](const Case& c, int) -> std::optional<Issue> {
        if (c.solver.dt_min <= c.solver.dt_max) return std::nullopt;
        return Issue{"simulation.dt_min",
                     fmt::format("must not exceed simulation.dt_max = {}",
                                 format_value(Value(double(c.solver.dt_max))))};
      },
      [](const Case& c, int dim) -> std::optional<Issue> {
        const auto& pl = c.symmetry.planes;
        for (std::size_t k = 0; k < pl.size(); ++k) {
          if (dim == 2 && pl[k] == "z")
            return Issue{"simulation.symmetry_planes", "\"z\" is not an axis of a 2D case"};
          if (std::count(pl.begin(), pl.end(), pl[k]) > 1)
            return Issue{"simulation.symmetry_planes",
                         fmt::format("names the axis \"{}\" twice", pl[k])};
        }
        return std::nullopt;
      },
      [](const Case& c, int) -> std::optional<Issue> {
        const Real r = c.solver.re_surface_test;
        if (r == 0 || r > 1) return std::nullopt;
        return Issue{"scheme.re_surface_test", "must be 0 (re_pnd) or > 1"};
      },
      [](const Case& c, int dim) {
        return check_min_max(c.solver.domain_min, c.solver.domain_max, dim, "simulation.domain_min",
                             "simulation.domain_max");
      },
  };
}

CaseSchema build() {
  CaseSchema s;
  for (auto* part : {simulation_params, fluid_and_physics_params, scheme_params, ppe_params,
                     decomposition_params, output_params})
    for (auto& p : part()) s.params.push_back(std::move(p));
  s.groups = geometry_groups();
  s.checks = case_checks();
  return s;
}

}  // namespace

std::string alias_key(const std::string& key, const std::string& alias) {
  const auto dot = key.rfind('.');
  return dot == std::string::npos ? alias : key.substr(0, dot + 1) + alias;
}

const Param<Case>* CaseSchema::find(const std::string& key) const {
  for (const auto& p : params) {
    if (p.key == key) return &p;
    for (const auto& a : p.aliases)
      if (alias_key(p.key, a) == key) return &p;
  }
  return nullptr;
}

const Group* CaseSchema::find_group(const std::string& key) const {
  for (const auto& g : groups)
    if (g.key == key) return &g;
  return nullptr;
}

const CaseSchema& case_schema() {
  static const CaseSchema schema = build();
  return schema;
}

}  // namespace mps::io
