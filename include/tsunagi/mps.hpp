#pragma once
// MPS operators and kernels (method.md sections 1-2). Kernels loop over owned particles,
// read ghosts through the neighbour list, and never communicate.
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Dense>

#include "tsunagi/neighbour_list.hpp"
#include "tsunagi/particles.hpp"

namespace tsunagi {

/// The kernel of the particle number density that the PPE source and the compressibility
/// diagnostics use. Singular: the paper's w = re/r - 1 (the operators always use it).
/// Poly6: (1 - r^2/re^2)^3, whose lattice sum hardly depends on the arrangement, so a
/// disordered fluid reaches n0 at nearly the lattice density (docs/numerics.md, "Dilation").
enum class DensityKernel { Singular, Poly6 };

/// Constants of the initial lattice: n0 (PND of an interior particle), lambda (Laplacian
/// model constant, m^2) and N0 (its neighbour count), computed by summing over the lattice.
struct MpsConstants {
  int dim = 3;
  double l0 = 0, re = 0;
  double n0 = 0, lambda = 0;  // of w = re/r - 1: the operators' constants
  int N0 = 0;
  DensityKernel densityKernel = DensityKernel::Singular;
  double densityN0 = 0;       // lattice number density with densityKernel (= n0 when singular)
};
MpsConstants latticeConstants(int dim, double l0, double reRatio, DensityKernel kernel = DensityKernel::Singular);

/// w(r) = re/r - 1 for 0 < r < re, else 0.
inline double weight(double r, double re) { return (r > 0 && r < re) ? re / r - 1.0 : 0.0; }

/// The number-density kernel: w(r) or (1 - r^2/re^2)^3 (from r^2, for r < re; 0 at r = 0
/// is never asked for, a particle is not its own neighbour).
inline double densityWeight(double r2, double re, DensityKernel k) {
  if (k == DensityKernel::Singular) return weight(std::sqrt(r2), re);
  const double q = 1.0 - r2 / (re * re);
  return q > 0 ? q * q * q : 0.0;
}

/// Dummy particles only fill the number density; every other kind carries a pressure.
inline bool hasPressure(Kind k) { return k != Kind::Dummy; }

/// n_i = sum_j w(r_ij) and N_i = #{j : r_ij < re}, for owned i.
void numberDensity(Particles& p, const NeighbourList& nl, const MpsConstants& c,
                   std::vector<std::int32_t>& neighbourCount);

/// Free surface: N_i < threshold * N0 (Tanaka & Masunaga's count criterion). Sets
/// p.surface for owned particles; dummy particles are never on the surface (not in the PPE).
void markFreeSurface(Particles& p, const std::vector<std::int32_t>& neighbourCount,
                     const MpsConstants& c, double threshold);

/// Explicit acceleration of owned fluid particles: nu <lap u> + g, with non-slip walls
/// (wall and dummy particles carry the wall velocity). Writes acc for owned i (0 for others).
void viscousAcceleration(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
                         double viscosity, std::vector<Vec3>& acc);

/// <div u>_i = (d/n0) sum_j (u_j - u_i).r_ij w / r^2 over particles with a pressure.
double velocityDivergence(const Particles& p, const NeighbourList& nl, const MpsConstants& c, std::size_t i);

/// Stabilised gradient (d/n0) sum_j (P_j - Phat_i) r_ij w / r^2, Phat_i = min(P_i, min_j P_j),
/// over all neighbours (dummy particles carry the pressure extrapolated from the wall).
Vec3 pressureGradient(const Particles& p, const NeighbourList& nl, const MpsConstants& c, std::size_t i);

/// Dummy particles take the kernel-weighted mean pressure of the wall particles within re,
/// so that the gradient near a wall sees a complete stencil (owned dummies; reads ghosts).
/// With rhoG = rho g (the hydrostatic wall pressure) each wall's pressure is carried to the
/// dummy by the Neumann condition, P_w + rhoG.(r_dummy - r_w) (Adami, Hu & Adams 2012), and
/// the result is clamped at 0 like the fluid's; rhoG = 0 is the mean.
void extrapolateDummyPressure(Particles& p, const NeighbourList& nl, const MpsConstants& c, const Vec3& rhoG = Vec3{});

/// One row of the PPE  sum_j a_ij (P_i - P_j) + (rho alpha / dt^2) P_i = -source_i,
/// a_ij = (2d / (lambda n0)) w_ij over neighbours with a pressure; neighbours that are not
/// rows (P = 0: the free surface, or spray when the surface is extrapolated) enter the
/// diagonal only. Symmetric positive definite when every connected set of rows touches a
/// P = 0 particle or a surface row, or alpha > 0.
///
/// extrapolatedSurface: a free-surface particle i is a row too, with no source,
///   sum_j a_ij (P_i - P_j) + kappa_i P_i = 0,   kappa_i = (2d / (lambda n0)) (2 / l0) |m_i|,
/// m_i = sum_j w_ij r_ij its first moment (pointing into the water). For any linear field
/// P = P_i + G.r this is P_i = -(l0/2) n.G with n = -m_i/|m_i|: the linear extrapolation of
/// P vanishes half a spacing outside the particle, on the water's surface, rather than at
/// the particle. The row stays symmetric (a_ij = a_ji) and diagonally dominant.
struct PpeRow {
  double diagonal = 0, rhs = 0;
  std::vector<std::int64_t> columns;  // global rows of unknown neighbours
  std::vector<double> values;
};
struct PpeParameters {
  double density = 1000, dt = 1e-3, gamma = 0.01, compressibility = 1e-9;
  bool extrapolatedSurface = false;
  // > 0: the PND weight follows the step, gamma = min(1, (dt / tau)^2) with this relaxation time
  // tau [s], so that the source's PND term is -(rho / tau^2) (n* - n0) / n0 at any step.
  double pndRelaxationTime = 0;
  // Non-zero (rho g, the hydrostatic wall pressure): a dummy neighbour j of a row enters its
  // Laplacian as a ghost with P_j = P_i + wallGhost.r_ij, the Neumann condition dP/dn = rho g.n;
  // zero: dummies are absent from the Laplacian.
  Vec3 wallGhost;
};
/// The weight gamma of the PND term at this step: pp.gamma, or min(1, (dt / tau)^2) when a
/// relaxation time tau is set.
double pndWeight(const PpeParameters& pp);
void ppeRow(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
            const PpeParameters& pp, std::size_t i, PpeRow& row);

/// First-order gradient correction (Randles & Libersky; in MPS Khayyer & Gotoh 2011): the
/// matrix C_i = (sum_j w r_ij r_ij^T / r^2)^-1 that replaces d/n0 in the gradient, so that
/// C_i sum_j (phi_j - phi_i) r_ij w / r^2 is exact for a linear phi on any arrangement (on the
/// lattice C_i = (d/n0) I). Where the stencil is degenerate (det C_i^-1 below 0.2 of its
/// lattice value: spray, lone pairs; a flat free surface is about 0.4 and is corrected) it
/// falls back to (d/n0) I. In 2D (the x-z plane) the y row is the lattice's.
Eigen::Matrix3d gradientCorrection(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
                                   std::size_t i);

/// Pressure correction of owned fluid particles: u += -(dt/rho) grad P, x += dt * that.
/// corrected: the gradient uses gradientCorrection (mps.gradient_correction) instead of d/n0.
void correctFluid(Particles& p, const NeighbourList& nl, const MpsConstants& c, double density, double dt,
                  bool corrected = false);

/// Collision model: owned fluid particles closer than `distance` to another fluid particle,
/// or than `wallDistance` to a wall, dummy or body particle, and approaching it exchange
/// momentum with restitution e (walls and bodies as infinite mass). Returns the number of
/// collisions. Velocities of owned particles change; positions move by the change times dt.
std::size_t collide(Particles& p, const NeighbourList& nl, double distance, double wallDistance,
                    double restitution, double dt);

/// Particle shifting (Lind et al. 2012; the velocity-scaled form of Skillen et al. 2013 and
/// Khayyer et al. 2017): owned fluid particles move down the gradient of the particle
/// concentration, dr_i = -A re |u_i| dt <grad C>_i with <grad C>_i = (d/n0) sum_j r_ij w / r^2
/// over every neighbour (walls, dummies and bodies too, so fluid keeps l0 from them). On the
/// free surface and next to it (a fluid neighbour on the surface) only the part tangential
/// to the surface is kept, n = -grad C / |grad C|, so the surface does not diffuse outwards.
/// A shift is capped at maxShift (m). Reads ghost positions and surface flags; all shifts are
/// computed before any is applied, so the result does not depend on the order or the ranks.
/// Returns the largest shift applied (m). docs/numerics.md, "Particle shifting and the corrected gradient".
double shiftParticles(Particles& p, const NeighbourList& nl, const MpsConstants& c, double coefficient,
                      double dt, double maxShift);

}  // namespace tsunagi

namespace tsunagi {

/// Paper eq. 15, the pressure interaction term: force on body particle i from the
/// neighbours j of the other phase (fluid, walls, other bodies):
///   F_i = -V (d / (Cn n0)) sum_j (P_i + P_j) r_ij w(r_ij) / r_ij^2,   V = l0^d.
/// The pairwise (P_i + P_j) form is antisymmetric, so the sum over a closed body surface
/// is a discrete surface integral of P n; Cn = 1 makes it exact for a uniform pressure on a
/// flat lattice face (docs/numerics.md derives it). For a wall particle i (a wave maker's
/// paddle) only fluid and body neighbours count: the load of the water on the paddle.
///
/// `bodyLevel` (one pressure per body, Pa; empty: all zero) is subtracted from every pressure
/// of the sum, (P_i + P_j - 2 L). A constant adds nothing to the exact surface integral, but
/// the discrete sum of a uniform pressure over disordered neighbours is not zero: it grows with
/// the absolute pressure, and pins a submerged body where it stands (docs/numerics.md, "Water
/// without a free surface"). With L the smallest particle pressure of a body wet all round the
/// sum sees only the pressure's variation over the body; a body with a particle on a free
/// surface has L = 0 (its wetted surface is open), eq. 15 unchanged.
/// Between two bodies the pair uses the smaller of their levels, so the two forces stay opposite.
///
/// `faceCorrection` (mps.body_face_correction; body particles only): the pair sum counts where
/// the other phase's particles happen to be, so a fluid compressed against a face by 3 % adds
/// some 5 % to its load and a gap takes it away, and a long time step leaves more compression.
/// The sum is divided by f_i = (sum_j r_ij w / r^2) . s_i / |s_i|^2 over the pairs it counts,
/// s_i = -sum_{j in the body} r_ij w / r^2 the share the lattice would give (a body keeps its
/// lattice; over a complete lattice the sum is zero). f = 1 on the lattice; the division is
/// applied for 0.8 <= f <= 1.2 (clamped above), blends back to 1 over 0.5 < f < 0.8 (a partly
/// wet particle keeps eq. 15's share), and not at all for particles without a face of their
/// own (|s_i| below a tenth of a flat face's) or with f <= 0.5.
Vec3 pressureInteractionForce(const Particles& p, const NeighbourList& nl, const MpsConstants& c,
                              std::size_t i, double cn, std::span<const double> bodyLevel = {},
                              bool faceCorrection = false);

/// Paper eq. 14, the velocity change of the pressure correction: F_i = m_i du_i / dt with
/// du_i = -(dt / rho_i) <grad P>_i, i.e. F_i = -V <grad P>_i.
Vec3 velocityChangeForce(const Particles& p, const NeighbourList& nl, const MpsConstants& c, std::size_t i);

/// Pressure probe: kernel-weighted sums over owned particles with a pressure within re of x
/// (the caller reduces over ranks and divides).
struct ProbeSums { double weightedPressure = 0, weight = 0; };
ProbeSums pressureProbeSums(const Particles& p, const MpsConstants& c, const Vec3& x);

/// Run-up probe (docs/scene.md, probes): the highest z of an owned fluid particle at x >= `from`
/// that touches the bed (a fixed wall particle, kind Wall with no wave maker, within 1.5 l0)
/// and has at least `minNeighbours` fluid neighbours within re (a lone drop does not count);
/// -infinity when none does. The caller takes the maximum over ranks.
double runupHeight(const Particles& p, const NeighbourList& nl, const MpsConstants& c, double from, int minNeighbours);

/// Wave gauge: the water column at a vertical line from the fluid volume around it,
///   depth = sum_i V tent_w(x_i - x_g) a(y_i) (3D),  tent_w(s) = max(0, 1 - |s|/w) / w,
/// with V = l0^d and w = halfWidth along x (2 l0 when 0): a smooth, sub-particle measure of
/// the local water depth (a particle crossing the line changes it gradually); a wider w
/// averages out the particle-scale surface noise of waves much longer than w. Across (3D):
/// a(y) = 1 / periodicWidthY over a slab periodic in y (the flume is uniform across, and a
/// tent wider than a thin slab would need its periodic images), else tent_2l0(y_i - y_g).
/// Sums over owned fluid particles; the caller reduces over ranks.
double gaugeColumnDepth(const Particles& p, const MpsConstants& c, const Vec3& line, double halfWidth = 0,
                        double periodicWidthY = 0);

}  // namespace tsunagi
