// The solver's set-up of a case (solverSetupOfCase.hpp).
#include "application/solverSetupOfCase.hpp"

#include "neighbour/caseCells.hpp"
#include "physics/tankMotion.hpp"

namespace sph {

template <int D>
SolverSetup<D> solverSetupOfCase(const CaseDescription& description, const StateInfo& start,
                                 const FluidProperties<D>& fluid, const SchemeSettings& schemes,
                                 const ControlSettings& control, const MotionSettings& motion,
                                 const CaseDirectory& caseDir)
{
    SolverSetup<D> setup;
    setup.fluid = fluid;
    setup.dx = description.dx;
    setup.h = schemes.hdx * setup.dx;
    setup.cfl = control.cfl;
    const CaseBox<D> box = caseBox<D>(description);
    setup.boxLo = box.lo;
    setup.boxHi = box.hi;
    setup.periodic = box.periodic;
    setup.wallGuard = schemes.wallGuard && description.walls();
    // The guard planes: the centres of the first wall-particle layer, dx/2 beyond each face. Fluid
    // packed against a wall under a large load crosses the face itself by a fraction of dx
    // without harm; beyond the first layer it is inside the wall.
    const Vec<D> lo = description.lo<D>(), hi = description.hi<D>();
    const Vec<D> halfSpacing = Vec<D>::Constant(0.5 * setup.dx);
    setup.guardLo = lo - halfSpacing;
    setup.guardHi = hi + halfSpacing;
    setup.wallVelocity = WallVelocityRule<D>{schemes.wallVelocity, lo, hi};
    setup.freeSurfaceEveryStage = schemes.freeSurfaceEveryStage;
    setup.up = fluid.g.norm() > 0.0 ? Vec<D>(-fluid.g.normalized()) : Vec<D>::Unit(D - 1);
    const TankKinematics restart{start.tankDisplacement, start.tankVelocity, 0.0};
    setup.tank = makeTankMotion(motion, caseDir.root(), start.hasTankState ? &restart : nullptr, start.tankFluidForce);
    return setup;
}

template SolverSetup<2> solverSetupOfCase<2>(const CaseDescription&, const StateInfo&, const FluidProperties<2>&,
                                             const SchemeSettings&, const ControlSettings&, const MotionSettings&,
                                             const CaseDirectory&);
template SolverSetup<3> solverSetupOfCase<3>(const CaseDescription&, const StateInfo&, const FluidProperties<3>&,
                                             const SchemeSettings&, const ControlSettings&, const MotionSettings&,
                                             const CaseDirectory&);

} // namespace sph
