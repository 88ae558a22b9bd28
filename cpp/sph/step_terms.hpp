// Zone terms: per-particle corrections applied after every step, in the order they were added
// (the damping zone now, a relaxation zone next). Each kind is one small HF_HD function of the
// particle's position and velocity; apply_zone_terms runs the ordered list for one particle.
//
// Damping zone (Altomare et al. 2017, seed appendix D eqs. 10-11): v <- v f,
//   f = 1 - dt beta ((x - x0)/(x1 - x0))^2,
// the quadratic ramp held at 1 beyond x1 (the zone runs on to the wall); x1 < x0 damps towards
// -x. f is floored at 0 so that a long step cannot reverse a velocity.
#pragma once
#include "common.hpp"
#include "particles.hpp"

namespace hf {

enum ZoneKind : int { ZONE_DAMPING = 0 };

struct ZoneTerm {
    int kind = ZONE_DAMPING;
    double x0 = 0.0, x1 = 1.0;         // start and end of the ramp [m]
    double zmin = -1e30, zmax = 1e30;  // vertical extent [m]
    double beta = 10.0;                // strength [1/s]
};

HF_HD float damping_factor(double x, double z, double dt, const ZoneTerm& d) {
    if (z < d.zmin || z > d.zmax) return 1.0f;
    double xi = (x - d.x0) / (d.x1 - d.x0);
    if (xi <= 0.0) return 1.0f;
    if (xi > 1.0) xi = 1.0;
    const double f = 1.0 - dt * d.beta * xi * xi;
    return f > 0.0 ? (float)f : 0.0f;
}

// Symplectic restarts from the end-of-step velocity, so correcting it is enough; Verlet's
// leapfrog also steps from v^{n-1}, which is corrected alike so that the two chains stay
// consistent (both_chains).
HF_HD void apply_zone_terms(const ParticleView& v, long i, const ZoneTerm* terms, int nterms,
                            double dt, bool both_chains) {
    if (v.type[i] != FLUID) return;
    for (int t = 0; t < nterms; ++t) {
        const ZoneTerm& term = terms[t];
        float f = 1.0f;
        if (term.kind == ZONE_DAMPING) f = damping_factor(v.x[i], v.z[i], dt, term);
        if (f == 1.0f) continue;
        v.vx[i] *= f;
        v.vz[i] *= f;
        if (both_chains) {
            v.vx_prev[i] *= f;
            v.vz_prev[i] *= f;
        }
    }
}

}  // namespace hf
