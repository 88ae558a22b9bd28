// Pair physics of weakly-compressible SPH (seed appendix D eqs. 1-4; DualSPHysics, Crespo et al.
// 2015; Domínguez et al. 2022). Each term is a small HF_HD function on scalars, so the CPU loop
// and a later CUDA loop call the same code.
//
//   continuity   d rho_a/dt = sum_b m_b (v_a - v_b) . grad_a W_ab  + D_a               (eq. 1)
//   momentum     d v_a/dt   = -sum_b m_b (P_a + P_b)/(rho_a rho_b) grad_a W_ab + visc + g (eq. 2)
//   Tait EOS     P = B ((rho/rho0)^gamma - 1),  B = c0^2 rho0 / gamma                     (eq. 4)
//
// Differences from the paper: the pressure term is the symmetric (P_a + P_b)/(rho_a rho_b) form of
// eq. 2, optionally with the kernel gradient corrected (below); the density diffusion term D_a
// acts between fluid particles only (as DualSPHysics does with DBC, where diffusion towards
// boundary particles would pull the wall density down).
#pragma once
#include <cmath>

#include "common.hpp"
#include "kernel.hpp"

namespace hf {

// Tait equation of state (seed appendix D eq. 4), P = B ((rho/rho0)^gamma - 1). DualSPHysics'
// gamma = 7 is written out as products, four multiplications where powf costs tens of cycles
// (it is evaluated per particle and pass, and per pair in the gauges' sums); any other gamma
// takes powf.
HF_HD float tait_pressure(float rho, const Params& p) {
    const float r = rho / p.rho0;
    if (p.gamma == 7.0f) {
        const float r2 = r * r;
        return p.B * (r2 * r2 * r2 * r - 1.0f);
    }
    return p.B * (powf(r, p.gamma) - 1.0f);
}

// Constants of the pair terms, derived once from Params so the pair loop does no repeated work.
struct PairConstants {
    float h, inv_h, grad_coef, support2, eta2;
    float mass_fluid, mass_bound;  // m_b of fluid and boundary neighbours
    float gx, gz;                  // gravity, for the force limit of the time step
    float av;         // alpha c0 h: artificial viscosity
    float nu4;        // 4 nu: laminar viscosity
    float visc_bound; // viscosity factor of fluid-boundary pairs
    float ddt;        // 2 delta h c0: density diffusion
    float hydro_k1, hydro_k2;  // Fourtakas hydrostatic density: rho^H_ba = k1 dz + k2 dz^2
    int viscosity, density_diffusion, gradient_correction;
};

inline PairConstants make_pair_constants(const Params& p) {
    PairConstants c;
    c.h = p.h;
    c.inv_h = 1.0f / p.h;
    c.grad_coef = wendland_grad_coef(p.h);
    c.support2 = 4.0f * p.h * p.h;
    c.eta2 = 0.01f * p.h * p.h;
    c.mass_fluid = p.mass_fluid;
    c.mass_bound = p.mass_bound;
    c.gx = p.gx;
    c.gz = p.gz;
    c.av = p.visco * p.c0 * p.h;
    c.nu4 = 4.0f * p.visco;
    c.visc_bound = p.visco_bound_factor;
    c.ddt = 2.0f * p.delta * p.h * p.c0;
    // rho0 ((1 + y)^(1/gamma) - 1) with y = rho0 |g| dz / B, expanded to second order in y.
    const float y1 = p.rho0 * (-p.gz) / p.B, inv_g = 1.0f / p.gamma;
    c.hydro_k1 = p.rho0 * inv_g * y1;
    c.hydro_k2 = p.rho0 * 0.5f * inv_g * (inv_g - 1.0f) * y1 * y1;
    c.viscosity = p.viscosity;
    c.density_diffusion = p.density_diffusion;
    c.gradient_correction = p.gradient_correction;
    return c;
}

// What the pair loop reads of each neighbour: velocity, density, its inverse, the pressure and
// the pressure times the symmetric kernel gradient correction matrix B (with GRADIENT_KGC).
struct NeighbourState {
    float vx, vz, rho, inv_rho, p;
    float pbxx, pbxz, pbzz;
};

// Kernel gradient correction (Bonet & Lok 1999, CMAME 180; Randles & Libersky 1996):
//   M_a = -sum_b V_b (r_a - r_b) (x) grad_a W_ab,   B_a = M_a^-1,
// so that sum_b V_b (f_b - f_a) B_a grad_a W_ab is exact for any linear f on any particle set.
// M is the identity in a full, ordered support. It is summed pair by pair (a symmetric 2x2
// matrix) in the interaction pass and inverted once per particle.
struct CorrectionSums {
    float mxx, mxz, mzz;
};

// Near the free surface the support is truncated and M tends to singular (its smallest eigenvalue
// lambda falls from 1 inside to about 0.5 at the surface and to 0 for a lone particle), so the
// correction is blended out: B = w M^-1 + (1 - w) I with w rising linearly from 0 at lambda = 0.2
// to 1 at lambda = 0.4. Chosen on the standing wave (dp = 0.04 m, alpha = 0.01, before the
// neighbour-search fix; validation/standing_wave): the blend 0.2-0.4 lost 5.2 % per period,
// 0.4-0.6 5.6 %, 0.75-0.95 7.2 %, no correction 8.8 %, and 0-0.2 (correcting the surface
// particles fully) 6.2 %.
//
// In the interior it is blended out too, w falling from 1 at lambda = 0.96 to 0 at 0.985. There
// M departs from I only by the particles' disorder (lambda 0.987-1.0 below z = -0.15 m in Wave #1
// at dp 0.04 m after 21 s), and correcting that noise under the large hydrostatic pressure gives
// a force of order P div(B) that is neither central nor conservative: in the standing wave at
// alpha = 0 the fluid then gained energy (0.04 of the wave's over 3 periods where the standard
// form lost 0.15), and in long flume runs it grew eddies 0.5-1 m across (validation/wave1,
// interior.py: rms bin-mean w departure at z = -0.3 m 9 mm/s at 12 s, 27 mm/s at 21 s; with
// this interior blend 13 and 14 mm/s, as with the standard form). The band keeps the correction
// on the layers near the surface, where M departs from I by the support's truncation.
constexpr float KGC_LAMBDA_OFF = 0.2f, KGC_LAMBDA_FULL = 0.4f;
constexpr float KGC_NOISE_FULL = 0.96f, KGC_NOISE_OFF = 0.985f;

HF_HD void set_correction(const CorrectionSums& m, float& bxx, float& bxz, float& bzz) {
    const float det = m.mxx * m.mzz - m.mxz * m.mxz;
    const float half_tr = 0.5f * (m.mxx + m.mzz);
    const float lambda = half_tr - sqrtf(fmaxf(half_tr * half_tr - det, 0.0f));
    const float rise = (lambda - KGC_LAMBDA_OFF) / (KGC_LAMBDA_FULL - KGC_LAMBDA_OFF);
    const float fall = (KGC_NOISE_OFF - lambda) / (KGC_NOISE_OFF - KGC_NOISE_FULL);
    float w = fminf(rise, fall);
    w = w < 0.0f ? 0.0f : (w > 1.0f ? 1.0f : w);
    const float wd = w > 0.0f ? w / det : 0.0f;
    bxx = wd * m.mzz + (1.0f - w);
    bxz = -wd * m.mxz;
    bzz = wd * m.mxx + (1.0f - w);
}

// Monaghan (1992) artificial viscosity Pi_ab, applied to approaching pairs only:
//   Pi_ab = -alpha c0 mu_ab / rho_mean,  mu_ab = h v_ab.r_ab / (r^2 + eta^2),  eta^2 = 0.01 h^2.
// 1/rho_mean is taken as the mean of 1/rho_a and 1/rho_b (no division in the pair loop); it
// differs from 2/(rho_a + rho_b) by ((rho_a - rho_b)/(rho_a + rho_b))^2 relative, below 1e-4
// while densities stay within 2 % of each other, as weak compressibility keeps them.
HF_HD float artificial_viscosity(float vr_dot, float inv_r2eta, const NeighbourState& a,
                                 const NeighbourState& b, const PairConstants& c) {
    const float pi = -c.av * vr_dot * inv_r2eta * 0.5f * (a.inv_rho + b.inv_rho);
    return vr_dot < 0.0f ? pi : 0.0f;
}

// Laminar viscosity of Lo & Shao (2002): the factor that multiplies v_ab in
//   d v_a/dt += sum_b m_b 4 nu (r_ab . grad_a W_ab) / ((rho_a + rho_b)(r^2 + eta^2)) v_ab.
HF_HD float laminar_viscosity_factor(float r_dot_gradw, float inv_r2eta, float rho_a, float rho_b,
                                     const PairConstants& c) {
    return c.nu4 * r_dot_gradw * inv_r2eta / (rho_a + rho_b);
}

// Density diffusion of Molteni & Colagrossi (2009), in DualSPHysics form:
//   D_a = 2 delta h c0 sum_b (rho_b - rho_a) (r_ba . grad_a W_ab) / (r^2 + eta^2) m_b / rho_b.
// With Fourtakas et al. (2019) the hydrostatic part of the density difference is removed first:
//   rho_ba -> rho_ba - rho^H_ba,  rho^H_ba = rho0 ((1 + rho0 g (z_a - z_b)/B)^(1/gamma) - 1),
// where the power is replaced by its second-order expansion: its argument is O(g 2h / c0^2),
// about 1e-3 in wave flumes, so the neglected term is below 1e-9 relative.
HF_HD float density_diffusion(float dz, float r_dot_gradw, float inv_r2eta, float rho_a,
                              const NeighbourState& b, float mass_b, const PairConstants& c) {
    float rho_ba = b.rho - rho_a;
    if (c.density_diffusion == DDT_FOURTAKAS)
        rho_ba -= (c.hydro_k1 + c.hydro_k2 * dz) * dz;  // dz = z_a - z_b
    // r_ba . grad_a W = -(r_ab . grad_a W)
    return -c.ddt * rho_ba * r_dot_gradw * inv_r2eta * mass_b * b.inv_rho;
}

// Per-particle sums of one interaction pass.
struct PairSums {
    float ax, az;      // acceleration without gravity [m/s^2]
    float drho;        // d rho / dt [kg/m^3/s]
    float visc_max;    // max_b |h v_ab.r_ab / (r^2 + eta^2)| for the time step (DualSPHysics)
    CorrectionSums m;  // the correction matrix M (with GRADIENT_KGC only)
};

// Everything the pair (a, b) contributes to both particles, dx, dz = r_a - r_b: to a's sums sa
// and to b's sums sb (grad_b W_ba = -grad_a W_ab, so each term is a's with the other mass and,
// for the antisymmetric ones, the opposite sign). The pair's kernel, distances and viscous
// factor are computed once for both. A gather loop passes a scratch sb that the compiler drops;
// the CPU's pass visits each pair once and keeps both (passes.hpp). visc_max goes to sa only
// (it is symmetric and only its largest value over all pairs is used).
// both_fluid enables the density diffusion term; between fluid and boundary the viscous term is
// scaled by visc_bound (DualSPHysics' ViscoBoundFactor).
HF_HD void add_pair(float dx, float dz, float r2, const NeighbourState& a,
                    const NeighbourState& b, float mass_a, float mass_b, bool both_fluid,
                    const PairConstants& c, PairSums& sa, PairSums& sb) {
    const float q = sqrtf(r2) * c.inv_h;
    const float F = wendland_grad_factor(q, c.grad_coef);
    const float frx = F * dx, frz = F * dz;  // grad_a W_ab
    const float dvx = a.vx - b.vx, dvz = a.vz - b.vz;
    const float vr_dot = dvx * dx + dvz * dz;
    const float r_dot_gradw = F * r2;
    const float inv_r2eta = 1.0f / (r2 + c.eta2);

    // Continuity equation (eq. 1): (v_b - v_a) . grad_b W_ba = (v_a - v_b) . grad_a W_ab.
    const float dv_gradw = dvx * frx + dvz * frz;
    sa.drho += mass_b * dv_gradw;
    sb.drho += mass_a * dv_gradw;
    if (both_fluid && c.density_diffusion != DDT_NONE) {
        sa.drho += density_diffusion(dz, r_dot_gradw, inv_r2eta, a.rho, b, mass_b, c);
        sb.drho += density_diffusion(-dz, r_dot_gradw, inv_r2eta, b.rho, a, mass_a, c);
    }

    // Momentum equation (eq. 2): pressure and viscous terms. With the correction, each side's
    // pressure takes its own B: -sum_b m_b (P_a B_a + P_b B_b) grad_a W_ab / (rho_a rho_b). That
    // is still antisymmetric in a and b (momentum is conserved) and keeps the P_a sum_b V_b
    // grad_a W_ab part of the standard form, which holds the particles evenly spaced; the
    // (P_b - P_a) B_a form, consistent to first order, lost that hold and the fluid's volume
    // grew (validation/standing_wave). So this form corrects the gradient's direction and scale
    // on disordered particles, not its zeroth-order error.
    float coef = 0.0f;
    if (c.gradient_correction == GRADIENT_KGC) {
        // M_a and M_b take the same product: grad_b W_ba (x) r_ba = grad_a W_ab (x) r_ab.
        const float mxx = frx * dx, mxz = frx * dz, mzz = frz * dz;
        const float vol_a = mass_a * a.inv_rho, vol_b = mass_b * b.inv_rho;
        sa.m.mxx -= vol_b * mxx;
        sa.m.mxz -= vol_b * mxz;
        sa.m.mzz -= vol_b * mzz;
        sb.m.mxx -= vol_a * mxx;
        sb.m.mxz -= vol_a * mxz;
        sb.m.mzz -= vol_a * mzz;
        const float inv_rho_ab = a.inv_rho * b.inv_rho;
        const float pxz = a.pbxz + b.pbxz;
        const float fx = inv_rho_ab * ((a.pbxx + b.pbxx) * frx + pxz * frz);
        const float fz = inv_rho_ab * (pxz * frx + (a.pbzz + b.pbzz) * frz);
        sa.ax -= mass_b * fx;
        sa.az -= mass_b * fz;
        sb.ax += mass_a * fx;
        sb.az += mass_a * fz;
    } else {
        coef = (a.p + b.p) * a.inv_rho * b.inv_rho;
    }
    const float visc_scale = both_fluid ? 1.0f : c.visc_bound;
    if (c.viscosity == VISCO_ARTIFICIAL) {
        coef += visc_scale * artificial_viscosity(vr_dot, inv_r2eta, a, b, c);
    } else {
        const float lam = visc_scale *
                          laminar_viscosity_factor(r_dot_gradw, inv_r2eta, a.rho, b.rho, c);
        sa.ax += mass_b * lam * dvx;
        sa.az += mass_b * lam * dvz;
        sb.ax -= mass_a * lam * dvx;
        sb.az -= mass_a * lam * dvz;
    }
    sa.ax -= mass_b * coef * frx;
    sa.az -= mass_b * coef * frz;
    sb.ax += mass_a * coef * frx;
    sb.az += mass_a * coef * frz;

    const float mu = fabsf(c.h * vr_dot * inv_r2eta);
    sa.visc_max = mu > sa.visc_max ? mu : sa.visc_max;
}

}  // namespace hf
