#pragma once
// The PPE of a jittered 2D tank (30 x 20 water particles, l0 = 0.01 m, in a
// container 0.3 m wide): a matrix with surface, wall and dummy rows and a
// non-trivial source term, shared by the PPE tests of one and many ranks.
#include <random>

#include "mps/neighbor/neighbor_search.hpp"
#include "mps/operators/operators.hpp"
#include "mps/ppe/pressure_system.hpp"
#include "mps/setup/particle_builder.hpp"
#include "tank.hpp"

namespace mps::test {

struct PpeTank {
  SolverParams s;
  SchemeConstants c;
  ParticleSet<2> p{exec::Backend::host};
  NeighborSearch<2> nb{exec::Backend::host};
  ppe::PressureSystem<2> sys{exec::Backend::host};
  Real dt = 5e-4;

  explicit PpeTank(SourceTerm st = SourceTerm::kondo_koshizuka2011) {
    s.dimension = 2;
    s.particle_spacing = 0.01;
    s.source_term = st;
    p = build_particles<2>(water_in_tank({0.3, 0.2, 0}, {0.3, 0.3, 0}), s);
    c = make_scheme_constants(s);
    // A random compression so that the source term is not trivial.
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-0.03, 0.03);
    for (std::size_t i = 0; i < p.size(); ++i)
      if (p.kind.data()[i] == kind_code(Kind::fluid))
        for (int d = 0; d < 2; ++d) p.pos.data()[i][d] += Real(u(rng) * s.particle_spacing);
    nb.update(p, c.re_max, true);
    ParticleView<2> v = p.view();
    ops::compute_pnd<2>(exec::Backend::host, v, nb.list(), c.re_pnd, v.pnd);
    for (std::size_t i = 0; i < p.size(); ++i) {
      v.pnd_k[i] = v.pnd[i] * Real(0.999);
      v.pnd_km1[i] = v.pnd[i] * Real(0.998);
    }
    ops::detect_free_surface<2>(exec::Backend::host, v, nb.list(), s, c);
    sys.assemble(v, nb.list(), s, c, dt);
  }
};

}  // namespace mps::test
