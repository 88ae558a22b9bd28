// Per-particle bodies of the two neighbour passes, over raw views (STYLE.md example 11): the
// interaction pass (continuity, momentum, kernel gradient correction; interaction.hpp has the
// pair physics) and the kernel sums at sampling points. Both walk neighbours with
// for_each_candidate (neighbours.hpp), so the OpenMP loops of the engine and a CUDA kernel call
// the same code.
#pragma once
#include <cmath>

#include "common.hpp"
#include "interaction.hpp"
#include "kernel.hpp"
#include "neighbours.hpp"
#include "particles.hpp"

namespace hf {

// What the interaction pass reads of all particles: double positions for accepted pairs, float
// positions relative to the grid for the cheap support test of candidates, the packed neighbour
// state, the types and the sorted cell numbers.
struct InteractionView {
    const double *x, *z;
    const float *xf, *zf;
    const uint8_t* type;
    const NeighbourState* ns;
    const uint32_t* cell;
};

// Pressure from the EOS once per particle, packed with velocity and density for the pair loop.
HF_HD NeighbourState pack_neighbour_state(const ParticleView& v, long i, const Params& p) {
    const float rho = v.rho[i];
    const float pr = tait_pressure(rho, p);
    return {v.vx[i], v.vz[i], rho, 1.0f / rho, pr, pr * v.bxx[i], pr * v.bxz[i], pr * v.bzz[i]};
}

// The limits of the time step found at one particle (fluid only; zero elsewhere).
struct PassLimits {
    double force2, visc;
};

HF_HD float mass_of(bool fluid, const PairConstants& c) {
    return fluid ? c.mass_fluid : c.mass_bound;
}

// The end of an interaction pass at particle a, from its complete sums: its acceleration and
// density rate stored, the correction matrix set from M (fluid; a boundary particle keeps
// B = I), and the force part of its time-step limit returned (fluid only; zero elsewhere).
HF_HD double finish_particle(long a, const PairSums& sums, bool fluid, const PairConstants& c,
                             const ParticleView& out) {
    out.ax[a] = sums.ax;
    out.az[a] = sums.az;
    out.drho[a] = sums.drho;
    if (c.gradient_correction == GRADIENT_KGC) {
        // This pass's matrix corrects the next pass (half a step later: positions move by
        // 1e-3 dp in between), so the correction needs no neighbour loop of its own.
        if (fluid) {
            set_correction(sums.m, out.bxx[a], out.bxz[a], out.bzz[a]);
        } else {
            out.bxx[a] = 1.0f;
            out.bxz[a] = 0.0f;
            out.bzz[a] = 1.0f;
        }
    }
    if (!fluid) return 0.0;
    const double fx = sums.ax + c.gx, fz = sums.az + c.gz;
    return fx * fx + fz * fz;
}

// Particle a as one end of its pairs: what every pair reads of it, and the test and terms of
// one candidate b (within the support, not two boundary particles), added to a's sums sa and
// b's sums sb. Shared by both forms of the pass.
struct PairOrigin {
    double x, z;
    float xf, zf, mass;
    NeighbourState state;
    bool fluid;

    HF_HD PairOrigin(long a, const InteractionView& in, const PairConstants& c)
        : x(in.x[a]), z(in.z[a]), xf(in.xf[a]), zf(in.zf[a]),
          mass(mass_of(in.type[a] == FLUID, c)), state(in.ns[a]), fluid(in.type[a] == FLUID) {}

    HF_HD bool add(uint32_t b, const InteractionView& in, const PairConstants& c, PairSums& sa,
                   PairSums& sb) const {
        const float fx = xf - in.xf[b], fz = zf - in.zf[b];
        if (fx * fx + fz * fz >= c.support2) return false;
        const bool fluid_b = in.type[b] == FLUID;
        if (!fluid && !fluid_b) return false;
        const float dx = (float)(x - in.x[b]), dz = (float)(z - in.z[b]);
        add_pair(dx, dz, dx * dx + dz * dz, state, in.ns[b], mass, mass_of(fluid_b, c),
                 fluid && fluid_b, c, sa, sb);
        return true;
    }
};

// Gather: particle a's sums over all its neighbours (fluid-fluid and fluid-boundary pairs
// only), each pair computed from a's side. This is the form of a GPU kernel (one thread per
// particle, no writes to neighbours); the CPU runs interact_forward, which tests compare with
// this one. The particle itself is not skipped: its pair terms are exactly zero.
HF_HD PassLimits interact_particle(long a, const InteractionView& in, const CellView& g,
                                   const PairConstants& c, const ParticleView& out) {
    const PairOrigin origin(a, in, c);
    PairSums sums{}, unused{};
    auto visit = [&](uint32_t b) { origin.add(b, in, c, sums, unused); };
    for_each_candidate(g, (int)(in.cell[a] % g.nx), (int)(in.cell[a] / g.nx), visit);
    const double force2 = finish_particle(a, sums, origin.fluid, c, out);
    return {force2, origin.fluid ? (double)sums.visc_max : 0.0};
}

// Where the CPU's pass sums: per particle, the acceleration, density rate and (with the
// correction) M, added to by every pair the particle is in.
struct SumsView {
    float *ax, *az, *drho, *mxx, *mxz, *mzz;
};

// Each pair once (the CPU's pass; half the pair work of the gather): particle a with its
// forward neighbours (for_each_forward_candidate), both sides' terms added to the sums, a's
// own at the end. Two particles of one pass may add to the same neighbour, so the engine runs
// this over column blocks two colours apart (engine.cpp). Returns the largest viscous term of
// a's pairs (the pair's value is symmetric; fluid-boundary pairs count, as in the gather,
// where the fluid particle sees them).
inline float interact_forward(uint32_t a, const InteractionView& in, const CellView& g,
                              const PairConstants& c, const SumsView& acc) {
    const PairOrigin origin(a, in, c);
    const bool kgc = c.gradient_correction == GRADIENT_KGC;
    auto add_to = [&](uint32_t i, const PairSums& s) {
        acc.ax[i] += s.ax;
        acc.az[i] += s.az;
        acc.drho[i] += s.drho;
        if (kgc) {
            acc.mxx[i] += s.m.mxx;
            acc.mxz[i] += s.m.mxz;
            acc.mzz[i] += s.m.mzz;
        }
    };
    PairSums sums{};
    auto visit = [&](uint32_t b) {
        PairSums sb{};
        if (origin.add(b, in, c, sums, sb)) add_to(b, sb);
    };
    for_each_forward_candidate(g, a, (int)(in.cell[a] % g.nx), (int)(in.cell[a] / g.nx), visit);
    add_to(a, sums);
    return sums.visc_max;
}

// Kernel sums at a point over fluid particles:
// [sum V_b W, sum V_b W vx_b, sum V_b W vz_b, sum V_b W (P_b + rho_b g.(x - x_b))], V_b = m_b/rho_b.
struct PointSums {
    float w, u, v, p;
};

HF_HD PointSums sample_point(double px, double pz, const ParticleView& s, const CellView& g,
                             const Params& p) {
    const float support2 = 4.0f * p.h * p.h;
    PointSums out{0.0f, 0.0f, 0.0f, 0.0f};
    auto visit = [&](uint32_t b) {
        if (s.type[b] != FLUID) return;
        const float dx = (float)(px - s.x[b]), dz = (float)(pz - s.z[b]);
        const float r2 = dx * dx + dz * dz;
        if (r2 >= support2) return;
        const float vw = p.mass_fluid / s.rho[b] * wendland_w(sqrtf(r2) / p.h, p.kernel_alpha);
        out.w += vw;
        out.u += vw * s.vx[b];
        out.v += vw * s.vz[b];
        // Each particle's pressure carried to the point along the hydrostatic gradient,
        // p_b + rho_b g.(x_k - x_b) (Adami, Hu & Adams 2012, JCP 231, eq. 27, with the point at
        // rest): a point near a wall or the surface sees neighbours on one side only, whose
        // Shepard centroid is off the point by up to a dp or so.
        out.p += vw * (tait_pressure(s.rho[b], p) + s.rho[b] * (p.gx * dx + p.gz * dz));
    };
    for_each_candidate(g, (int)floor((px - g.x0) / g.size), (int)floor((pz - g.z0) / g.size),
                       visit);
    return out;
}

}  // namespace hf
