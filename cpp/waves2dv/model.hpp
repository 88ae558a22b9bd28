// Multi-layer non-hydrostatic wave model in one horizontal dimension (SWASH class).
//
// Equations (Zijlema & Stelling 2008; Zijlema, Stelling & Smit 2011), K equidistant sigma layers
// of thickness h/K, h = zeta + d:
//   global continuity   d zeta/dt + d/dx sum_k (h_k u_k) = 0
//   layer momentum      d u_k/dt + u_k d u_k/dx + [omega du/dsigma]_k
//                         = -g d zeta/dx - P_k(q) - friction (bed layer)
//   vertical momentum   d w/dt + u dw/dx + [omega dw/dz] = -d q/dz   (Keller box per layer)
//   layer continuity    d(h_k u_k)/dx + omega_{k+1} - omega_k = 0,  omega_m = w_m - u_m dz_m/dx
// with q the non-hydrostatic pressure (divided by rho) at the layer interfaces, q = 0 at the
// surface, omega_0 = 0 at the bed (w_0 = -u d(d)/dx).
// Discretisation: staggered grid (zeta, q, w at cell centres; u at faces); momentum predictor
// with the surface gradient at t^n, momentum-conservative horizontal and central vertical
// advection of u, explicit advection of w (limited upwind along the layers, central across),
// pressure correction,
// then the water level from the new velocities with upwinded face depths (Stelling &
// Duinmeijer 2003; second order, limited, where the stencil is wet): forward-backward in time,
// and the surface moves exactly with the layer continuity's vertical velocity;
// pressure correction: q^{n+1} solves the K layer-continuity equations of every column with
//   u^{n+1} = u* - dt P_k(q),
//   (w_{k+1} + w_k)^{n+1} = (w_{k+1} + w_k)^n - 2 dt (q_{k+1} - q_k) / h_k   (Keller box),
//   P_k = [d(h_k qbar_k)/dx - q_{k+1} dz_{k+1}/dx + q_k dz_k/dx] / h_k,  qbar_k = (q_k + q_{k+1})/2.
// The system is affine in q and couples a column with its two neighbours only: its
// block-tridiagonal matrix is assembled from the derivatives of the residual and solved directly.
// The slope terms u_m dz_m/dx of omega are taken from the predictor u* (not iterated).
// Wetting and drying (Stelling & Duinmeijer 2003): the face depth is the upwind water level
// over the higher of the two beds; faces shallower than min_depth are closed, cells shallower
// are dry and hydrostatic (q = 0), as are faces next to a dry cell, and columns shallower than
// 0.4 dx are hydrostatic; a face across which the water depth changes by half or more carries
// no non-hydrostatic pressure gradient (a backwash jump).
// Breaking: the hydrostatic front approximation (Smit, Zijlema & Stelling 2013): a column
// whose surface rises faster than alpha sqrt(g h) (alpha = 0.6) starts to break, and a column
// next to a breaking one keeps breaking while it rises faster than beta sqrt(g h) (beta = 0.3).
// A breaking column's non-hydrostatic pressure is held at zero (its equation is q = 0), while
// the faces between it and its neighbours keep their pressure gradient, so the non-breaking
// side can still correct the flow it hands over (without that the vertical velocity behind a
// bore front grows without bound).
// Vertical mixing (optional, on by default in the case schema): the turbulent shear stress
// tau/rho = nu_t du/dz between the layers with Prandtl's mixing length, l = kappa z sqrt(1 - z/h)
// (z above the bed, kappa = 0.41), the length that gives uniform open-channel flow its log law
// and parabolic eddy viscosity (Nezu & Nakagawa 1993, ch. 3), and nu_t = l^2 |omega| with the
// vorticity omega = du/dz - dw/dx as Baldwin & Lomax (1978) take it, implicit in u. Without it
// nothing limits the shear between the layers: in the surf zone of a 1:50 foreshore the bores
// drove the bed layer offshore at 1-3 m/s and the surface layer onshore as fast, whose
// momentum flux emptied the surf zone instead of setting the level up (validation/foreshore).
// The vorticity rather than du/dz, because the shear of unbroken waves is irrotational: with
// nu_t = l^2 |du/dz| a 3-layer wave of kd 1.3 grew 0.7 % over 6 m and the hybrid test's SPH
// wave past the zone 2.7 %; with the vorticity the wave changes by 0.06 %.
// Advection: momentum-conservative (Stelling & Duinmeijer 2003, upwind, second order limited
// by van Leer) everywhere,
// so a bore moves with the jump speed of its momentum balance; vertical advection through the
// layer interfaces with omega from the layer continuity, central (first-order upwind there was
// measured too diffusive).
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "blocktri.hpp"

namespace hf {

// Set field by field from Python (waves2dv.model); the defaults live in the case schema only,
// so these start at zero.
struct WaveModelParams {
    int nx = 0;             // cells
    int layers = 0;         // K
    double dx = 0.0;        // [m]
    double g = 0.0;         // [m/s^2]
    double manning = 0.0;   // Manning n [s m^-1/3] on the bed layer
    bool nonhydrostatic = false;
    double min_depth = 0.0; // [m] below it a cell is dry and a face closed
    bool breaking = false;  // hydrostatic front approximation
    double alpha = 0.0;     // onset: d zeta/dt > alpha sqrt(g h)
    double beta = 0.0;      // persistence next to a breaking column: d zeta/dt > beta sqrt(g h)
    bool vertical_mixing = false;  // turbulent shear stress between the layers (mixing length)
};

class WaveModel {
public:
    WaveModel(const WaveModelParams& p, std::vector<double> depth);

    // One step of length dt. u_west/u_east: layer velocities (bottom to top) at the boundary
    // faces, applied for this step (zeros for closed walls).
    void step(double dt, const std::vector<double>& u_west, const std::vector<double>& u_east);

    // Sponge weights s applied after every step (relaxation towards still water, Mayer et al.
    // 1998): zeta, w *= 1 - s_cell, u *= 1 - s_face. Empty vectors: no sponge.
    void set_sponge(std::vector<double> s_cell, std::vector<double> s_face);

    // Incident waves at the west boundary as harmonics: eta_I = r(t) sum_n A_n cos(w_n t + p_n),
    // u_I,k = r(t) sum_n U_nk cos(w_n t + p_n) (the mean over still-water layer k, bottom to
    // top) and u_I,m alike at the still-water interfaces m = 0..K (Ui_nm), r the start-up ramp
    // (1 - cos(pi t / T_ramp)) / 2; c the weakly reflective coefficient sqrt(g / d).
    void set_incident(std::vector<double> omega, std::vector<double> phase,
                      std::vector<double> eta_amp, std::vector<double> u_amp,
                      std::vector<double> u_interface_amp, double ramp_time, double c);

    // Steps up to t_end with the variable dt = cfl dx / max(sqrt(g h) + |u|) (at most dt_max),
    // the last one shortened to land on t_end: weakly reflective generation at the west,
    // u_k(west) = u_I,k^sigma + c (eta_I - zeta_0), closed wall at the east. Returns the steps
    // taken. u_I,k^sigma is the incident velocity over the moving sigma layer, to second order
    //   u_k^sigma = u_k + eta_I / d [(k + 1) u_I,k+1 - k u_I,k - u_k]   (interfaces k, k + 1),
    // so that sum_k (h / K) u_k^sigma is the wave's flux up to its surface (d u + eta u(0)):
    // with the still-water layer means alone a steep regular wave (H 0.15 m, T 2 s on 0.66 m)
    // got a free second harmonic of 0.15 of Stokes' bound one beside it, with these 0.05
    // (issue 31).
    long advance_to(double t_end, double cfl, double dt_max);
    double last_dt = 0.0;

    int nx() const { return p_.nx; }
    int layers() const { return p_.layers; }
    std::vector<double> zeta, u, w, q;   // zeta[i], u[j*K+k], w[i*(K+1)+m], q[i*(K+1)+m]
    std::vector<double> depth;           // still-water depth d[i] (bed at z = -d)
    std::vector<uint8_t> breaking;       // columns breaking (hydrostatic) in the next step
    double time = 0.0;

private:
    void predictor(double dt);
    // u and w after the pressure correction with q (nullptr: q = 0).
    void corrected_velocities(const std::vector<double>* qv, double dt, std::vector<double>& u_out,
                              std::vector<double>& w_out) const;
    // Layer-continuity residual of those velocities (q: for the dry and breaking rows q = 0).
    void continuity_residual(const std::vector<double>* qv, const std::vector<double>& u_in,
                             const std::vector<double>& w_in, std::vector<double>& r) const;
    void solve_pressure(double dt);
    void advect_vertical_velocity(double dt);
    void update_breaking(const std::vector<double>& zeta_old, double dt);
    double conservative_advection(int j, int k) const;
    void mix_vertically(int j, double dt);
    void assemble(double dt);
    // u_out -= dt P_k(q) at the faces where the non-hydrostatic pressure acts.
    void subtract_pressure_gradient(const std::vector<double>& qv, double dt,
                                    std::vector<double>& u_out) const;

    WaveModelParams p_;
    std::vector<double> h_, hface_, ustar_, w_old_, slope_u_, omega_;
    std::vector<double> sponge_cell_, sponge_face_, u_west_, u_east_;
    int sponge_start_ = 0;
    std::vector<double> inc_omega_, inc_phase_, inc_eta_, inc_u_, inc_ui_, ui_west_;
    double inc_ramp_ = 0.0, inc_c_ = 0.0;
    std::vector<char> wet_, open_, nh_face_;  // wet cells, open faces, faces with q gradient
    std::vector<char> hydro_;                 // columns with q = 0: dry or breaking
    std::vector<double> zeta_old_, w_face_, mixing_length2_;
    std::vector<double> r0_, ubuf_, wbuf_, rhs_, keller_;
    BlockTridiagonal A_;
};

}  // namespace hf
