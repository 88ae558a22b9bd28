// Time integration of one particle (DualSPHysics conventions, Domínguez et al. 2022 section 2.5).
//
// Symplectic position-Verlet (Leimkuhler et al. 1996), second order, the default:
//   predictor  rho^{n+1/2} = rho^n + dt/2 drho^n,  v^{n+1/2} = v^n + dt/2 a^n,  r^{n+1/2} = r^n + dt/2 v^n
//   corrector  rho^{n+1} = rho^n (2 - eps)/(2 + eps),  eps = -(drho^{n+1/2}/rho^{n+1/2}) dt,
//              v^{n+1} = v^n + dt a^{n+1/2},            r^{n+1} = r^n + dt (v^{n+1} + v^n)/2
// Verlet (Verlet 1967), with a first-order step every Ns steps to keep the two leapfrog chains
// from decoupling:
//   v^{n+1} = v^{n-1} + 2 dt a^n,  r^{n+1} = r^n + dt v^n + dt^2/2 a^n,  rho^{n+1} = rho^{n-1} + 2 dt drho^n
// Time step (Monaghan & Kos 1999, as DualSPHysics): dt = cfl min(dt_f, dt_cv [, dt_nu]),
//   dt_f = min_a sqrt(h/|f_a|),  dt_cv = h / (c0 + max_ab |h v_ab.r_ab/(r^2 + eta^2)|),
//   dt_nu = h^2 / (8 nu) for laminar viscosity.
// Each integrator is written as per-particle HF_HD bodies over a ParticleView; the engine's
// OpenMP loops (and a CUDA kernel) call them for every particle.
#pragma once
#include <cmath>

#include "boundary.hpp"
#include "common.hpp"
#include "particles.hpp"

namespace hf {

// What the update of one particle needs besides its own state.
struct StepConstants {
    float gx, gz;                 // gravity [m/s^2]
    float rho0;                   // floor of the boundary density (boundary.hpp)
    const BodyVelocity* body_vel; // per body, 0 = fixed
};

HF_HD float symplectic_corrected_density(float rho_start, float rho_mid, float drho_mid, float dt) {
    const float eps = -drho_mid / rho_mid * dt;
    return rho_start * (2.0f - eps) / (2.0f + eps);
}

// Symplectic predictor: half step from n to n+1/2 with the derivatives at n; the start of the
// step is kept in the *_prev arrays.
HF_HD void symplectic_predict(const ParticleView& v, long i, float hdt, const StepConstants& c) {
    v.x_prev[i] = v.x[i];
    v.z_prev[i] = v.z[i];
    v.vx_prev[i] = v.vx[i];
    v.vz_prev[i] = v.vz[i];
    v.rho_prev[i] = v.rho[i];
    if (v.type[i] == FLUID) {
        v.rho[i] += hdt * v.drho[i];
        v.vx[i] += hdt * (v.ax[i] + c.gx);
        v.vz[i] += hdt * (v.az[i] + c.gz);
        v.x[i] += hdt * v.vx_prev[i];
        v.z[i] += hdt * v.vz_prev[i];
        return;
    }
    v.rho[i] = boundary_density(v.rho[i] + hdt * v.drho[i], c.rho0);
    if (v.body[i] > 0) {
        const BodyVelocity b = c.body_vel[v.body[i]];
        v.vx[i] = b.vx;
        v.vz[i] = b.vz;
        v.x[i] += hdt * b.vx;
        v.z[i] += hdt * b.vz;
    }
}

// Symplectic corrector: full step from n with the derivatives at n+1/2.
HF_HD void symplectic_correct(const ParticleView& v, long i, double dt, const StepConstants& c) {
    const float fdt = (float)dt;
    const float rho_new = symplectic_corrected_density(v.rho_prev[i], v.rho[i], v.drho[i], fdt);
    if (v.type[i] == FLUID) {
        v.rho[i] = rho_new;
        v.vx[i] = v.vx_prev[i] + fdt * (v.ax[i] + c.gx);
        v.vz[i] = v.vz_prev[i] + fdt * (v.az[i] + c.gz);
        v.x[i] = v.x_prev[i] + dt * 0.5 * ((double)v.vx[i] + v.vx_prev[i]);
        v.z[i] = v.z_prev[i] + dt * 0.5 * ((double)v.vz[i] + v.vz_prev[i]);
        return;
    }
    v.rho[i] = boundary_density(rho_new, c.rho0);
    if (v.body[i] > 0) {
        v.x[i] = v.x_prev[i] + dt * (double)v.vx[i];
        v.z[i] = v.z_prev[i] + dt * (double)v.vz[i];
    }
}

// One Verlet step; euler: the first-order step that recouples the two leapfrog chains.
HF_HD void verlet_update(const ParticleView& v, long i, double dt, bool euler,
                         const StepConstants& c) {
    const float fdt = (float)dt;
    const float rho_base = euler ? v.rho[i] : v.rho_prev[i];
    const float rho_new = rho_base + (euler ? fdt : 2.0f * fdt) * v.drho[i];
    v.rho_prev[i] = v.rho[i];
    if (v.type[i] == FLUID) {
        const float ax = v.ax[i] + c.gx, az = v.az[i] + c.gz;
        const float vx_base = euler ? v.vx[i] : v.vx_prev[i];
        const float vz_base = euler ? v.vz[i] : v.vz_prev[i];
        v.x[i] += dt * v.vx[i] + 0.5 * dt * dt * ax;
        v.z[i] += dt * v.vz[i] + 0.5 * dt * dt * az;
        v.vx_prev[i] = v.vx[i];
        v.vz_prev[i] = v.vz[i];
        v.vx[i] = vx_base + (euler ? fdt : 2.0f * fdt) * ax;
        v.vz[i] = vz_base + (euler ? fdt : 2.0f * fdt) * az;
        v.rho[i] = rho_new;
        return;
    }
    v.rho[i] = boundary_density(rho_new, c.rho0);
    if (v.body[i] > 0) {
        const BodyVelocity b = c.body_vel[v.body[i]];
        v.vx_prev[i] = v.vx[i];
        v.vz_prev[i] = v.vz[i];
        v.vx[i] = b.vx;
        v.vz[i] = b.vz;
        v.x[i] += dt * b.vx;
        v.z[i] += dt * b.vz;
    }
}

inline double variable_dt(double force_max, double visc_max, const Params& p) {
    const double h = p.h;
    const double dt_f = force_max > 0.0 ? std::sqrt(h / force_max) : INFINITY;
    const double dt_cv = h / (p.c0 + visc_max);
    double dt = std::fmin(dt_f, dt_cv);
    if (p.viscosity == VISCO_LAMINAR && p.visco > 0.0f) dt = std::fmin(dt, h * h / (8.0 * p.visco));
    return p.cfl * dt;
}

}  // namespace hf
