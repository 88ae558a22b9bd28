// The wave model's time step: continuity, momentum predictor, non-hydrostatic pressure
// correction (see model.hpp for the equations and the discretisation).
#include "model.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hf {

// The value at a face seen from its upwind side: the upwind cell's (or face's) value `up`
// extrapolated by van Leer's limited slope, the harmonic mean of the differences behind and
// ahead (van Leer 1974; Sweby 1984: TVD, so no new extremum at a bore, and the face value
// stays between its two neighbours). The first-order upwind value alone (Stelling & Duinmeijer
// 2003) diffuses by |u| dx / 2, which grows with the wave: regular H 0.15 m, T 2 s on d 0.66 m
// lost 1.6 % of its first harmonic over 18 m (dx 0.025 m), H 0.01 m 0.1 %.
// Columns shallower than this many dx are hydrostatic and their layers unmixed (model.hpp).
constexpr double thin_column = 0.4;
// The most layers the vertical mixing's per-face scratch arrays hold.
constexpr int max_mixing_layers = 16;

static inline double limited_upwind(double up, double behind, double ahead) {
    const double back = up - behind, forward = ahead - up;
    return back * forward > 0.0 ? up + back * forward / (back + forward) : up;
}

WaveModel::WaveModel(const WaveModelParams& p, std::vector<double> d) : depth(std::move(d)), p_(p) {
    if ((int)depth.size() != p.nx) throw std::invalid_argument("depth must have nx values");
    if (p.layers < 1) throw std::invalid_argument("layers must be at least 1");
    if (p.vertical_mixing && p.layers > max_mixing_layers)
        throw std::invalid_argument("vertical mixing takes at most 16 layers");
    const int K = p.layers, n = p.nx;
    // Still water, or the bed itself where it stands above the still water level (dry land).
    zeta.assign(n, 0.0);
    for (int i = 0; i < n; ++i) zeta[i] = std::max(0.0, -depth[i]);
    wet_.assign(n, 1);
    hydro_.assign(n, 0);
    breaking.assign(n, 0);
    open_.assign(n + 1, 1);
    nh_face_.assign(n + 1, 0);
    u.assign((size_t)(n + 1) * K, 0.0);
    w.assign((size_t)n * (K + 1), 0.0);
    q.assign((size_t)n * (K + 1), 0.0);
    h_.assign(n, 0.0);
    hface_.assign(n + 1, 0.0);
    ustar_.assign(u.size(), 0.0);
    slope_u_.assign(w.size(), 0.0);
    A_.resize((size_t)n, K);
    // (l / dz)^2 at the interfaces m = 0..K, l = kappa z sqrt(1 - z/h), z = m h / K.
    constexpr double kappa = 0.41;
    mixing_length2_.assign(K + 1, 0.0);
    for (int m = 1; m < K; ++m) {
        const double s = double(m) / K, l = kappa * m * std::sqrt(1.0 - s);
        mixing_length2_[m] = l * l;
    }
}

void WaveModel::step(double dt, const std::vector<double>& u_west,
                     const std::vector<double>& u_east) {
    const int K = p_.layers, n = p_.nx;
    if ((int)u_west.size() != K || (int)u_east.size() != K)
        throw std::invalid_argument("boundary velocities need one value per layer");
    for (int k = 0; k < K; ++k) {
        u[k] = u_west[k];
        u[(size_t)n * K + k] = u_east[k];
    }

    // Face depths: the upwind water level over the higher bed (Stelling & Duinmeijer 2003),
    // so that the continuity equation keeps every depth positive; shallow faces are closed.
    // Where the cells either side and the ones behind them are wet the level is the limited
    // second-order upwind one; next to dry land, first order.
    const double hmin = p_.min_depth;
    for (int i = 0; i < n; ++i) {
        h_[i] = std::max(zeta[i] + depth[i], 0.0);
        wet_[i] = h_[i] > hmin;
        // Columns much flatter than a cell (h < 0.4 dx) are hydrostatic: there kh is small
        // anyway, and their stiff Keller box drove 2 dx oscillations in the thin backwash of
        // a breaking run-up (Synolakis H/d = 0.3 blew up at t* = 58-63 without this).
        hydro_[i] = !wet_[i] || breaking[i] || h_[i] < thin_column * p_.dx;
    }
    for (int j = 0; j <= n; ++j) {
        const int a = std::max(j - 1, 0), b = std::min(j, n - 1);
        double ubar = 0.0;
        for (int k = 0; k < K; ++k) ubar += u[(size_t)j * K + k];
        const bool wet_stencil = j > 1 && j < n - 1 && wet_[j - 2] && wet_[a] && wet_[b] &&
                                 wet_[j + 1];
        double level = std::max(zeta[a], zeta[b]);
        if (ubar > 0.0)
            level = wet_stencil ? limited_upwind(zeta[a], zeta[j - 2], zeta[b]) : zeta[a];
        else if (ubar < 0.0)
            level = wet_stencil ? limited_upwind(zeta[b], zeta[j + 1], zeta[a]) : zeta[b];
        hface_[j] = std::max(level + std::min(depth[a], depth[b]), 0.0);
        open_[j] = hface_[j] > hmin;
        // The non-hydrostatic pressure acts across open faces between wet cells, but not across
        // a jump of the water depth by half or more within one face, where the
        // sigma interfaces' slope terms of P_k are no longer small: with them a backwash jump
        // piled one cell up (Synolakis H/d = 0.3 blew up in the backwash with 2 and 4 layers,
        // and with 3 once the layers mixed).
        nh_face_[j] = open_[j] && wet_[a] && wet_[b] && j > 0 && j < n &&
                      std::fabs(h_[a] - h_[b]) < 0.5 * std::max(h_[a], h_[b]);
        if (!open_[j])
            for (int k = 0; k < K; ++k) u[(size_t)j * K + k] = 0.0;
    }

    zeta_old_ = zeta;
    predictor(dt);
    if (p_.nonhydrostatic) {
        solve_pressure(dt);
    } else {
        u = ustar_;
    }

    // Global continuity with the new velocities and the same face depths as the layer
    // continuity, so that the surface moves exactly with the vertical velocity there.
    for (int i = 0; i < n; ++i) {
        double q_in = 0.0, q_out = 0.0;
        for (int k = 0; k < K; ++k) {
            q_in += u[(size_t)i * K + k];
            q_out += u[(size_t)(i + 1) * K + k];
        }
        zeta[i] -= dt / p_.dx * (hface_[i + 1] * q_out - hface_[i] * q_in) / K;
        zeta[i] = std::max(zeta[i], -depth[i]);  // round-off only: upwinding keeps h >= 0
    }
    if (!sponge_cell_.empty()) {
        for (int i = sponge_start_; i < n; ++i) {
            zeta[i] *= 1.0 - sponge_cell_[i];
            for (int m = 0; m <= K; ++m) w[(size_t)i * (K + 1) + m] *= 1.0 - sponge_cell_[i];
        }
        for (int j = sponge_start_; j <= n; ++j)
            for (int k = 0; k < K; ++k) u[(size_t)j * K + k] *= 1.0 - sponge_face_[j];
    }
    if (p_.nonhydrostatic && p_.breaking) update_breaking(zeta_old_, dt);
    time += dt;
}

void WaveModel::update_breaking(const std::vector<double>& zeta_old, double dt) {
    const int n = p_.nx;
    std::vector<uint8_t> next(n, 0);
    for (int i = 0; i < n; ++i) {
        const double h = zeta[i] + depth[i];
        if (h <= p_.min_depth) continue;
        const double rise = (zeta[i] - zeta_old[i]) / dt, c = std::sqrt(p_.g * h);
        const bool near = breaking[i] || (i > 0 && breaking[i - 1]) ||
                          (i < n - 1 && breaking[i + 1]);
        next[i] = rise > p_.alpha * c || (near && rise > p_.beta * c);
    }
    breaking.swap(next);
}

void WaveModel::set_sponge(std::vector<double> s_cell, std::vector<double> s_face) {
    if (!s_cell.empty() && ((int)s_cell.size() != p_.nx || (int)s_face.size() != p_.nx + 1))
        throw std::invalid_argument("sponge weights need nx cell and nx + 1 face values");
    sponge_cell_ = std::move(s_cell);
    sponge_face_ = std::move(s_face);
    // The relaxation only acts from the first cell with a non-zero weight on.
    sponge_start_ = 0;
    while (sponge_start_ < (int)sponge_cell_.size() && sponge_cell_[sponge_start_] == 0.0)
        ++sponge_start_;
}

void WaveModel::set_incident(std::vector<double> omega, std::vector<double> phase,
                             std::vector<double> eta_amp, std::vector<double> u_amp,
                             std::vector<double> u_interface_amp, double ramp_time, double c) {
    const size_t m = omega.size();
    if (phase.size() != m || eta_amp.size() != m || u_amp.size() != m * p_.layers ||
        u_interface_amp.size() != m * (p_.layers + 1))
        throw std::invalid_argument("incident harmonics: omega, phase and eta amplitudes need "
                                    "one value each, u amplitudes one per layer each and one "
                                    "per interface each");
    inc_omega_ = std::move(omega);
    inc_phase_ = std::move(phase);
    inc_eta_ = std::move(eta_amp);
    inc_u_ = std::move(u_amp);
    inc_ui_ = std::move(u_interface_amp);
    inc_ramp_ = ramp_time;
    inc_c_ = c;
}

long WaveModel::advance_to(double t_end, double cfl, double dt_max) {
    const int K = p_.layers, n = p_.nx;
    u_west_.assign(K, 0.0);
    ui_west_.assign(K + 1, 0.0);
    u_east_.assign(K, 0.0);
    long steps = 0;
    while (time < t_end - 1e-12) {
        // CFL limit of the shallow-water celerity plus the flow speed.
        double speed = 1e-12, check = 0.0;
        for (int i = 0; i < n; ++i) {
            double umax = 0.0;
            for (int k = 0; k < K; ++k)
                umax = std::max(umax, std::fabs(u[(size_t)(i + 1) * K + k]));
            const double celerity = std::sqrt(p_.g * std::max(zeta[i] + depth[i], 0.0)) + umax;
            speed = std::max(speed, celerity);
            check += zeta[i] + celerity;  // NaN anywhere makes the sum NaN; max() would hide it
        }
        if (!std::isfinite(check) || !std::isfinite(speed))
            throw std::runtime_error("wave model unstable: non-finite state at t = " +
                                     std::to_string(time) + " s: lower the CFL number or refine "
                                     "the grid");
        double dt = std::min(cfl * p_.dx / speed, dt_max);
        if (time + dt > t_end - 1e-9 * dt) dt = t_end - time;
        // Incident wave at the end of the step, ramped.
        const double t = time + dt;
        const double r = (inc_ramp_ > 0.0 && t < inc_ramp_)
                             ? 0.5 * (1.0 - std::cos(3.14159265358979323846 * t / inc_ramp_))
                             : 1.0;
        double eta_i = 0.0;
        std::fill(u_west_.begin(), u_west_.end(), 0.0);
        std::fill(ui_west_.begin(), ui_west_.end(), 0.0);
        for (size_t m = 0; m < inc_omega_.size(); ++m) {
            const double cs = std::cos(inc_omega_[m] * t + inc_phase_[m]);
            eta_i += inc_eta_[m] * cs;
            for (int k = 0; k < K; ++k) u_west_[k] += inc_u_[m * K + k] * cs;
            for (int i = 0; i <= K; ++i) ui_west_[i] += inc_ui_[m * (K + 1) + i] * cs;
        }
        eta_i *= r;
        for (int k = 0; k < K; ++k) {
            const double mean = r * u_west_[k];
            const double sigma = mean + eta_i / depth[0] *
                                 ((k + 1) * r * ui_west_[k + 1] - k * r * ui_west_[k] - mean);
            u_west_[k] = inc_omega_.empty() ? 0.0 : sigma + inc_c_ * (eta_i - zeta[0]);
        }
        step(dt, u_west_, u_east_);
        last_dt = dt;
        ++steps;
    }
    return steps;
}

void WaveModel::predictor(double dt) {
    const int K = p_.layers, n = p_.nx;
    const double dx = p_.dx, g = p_.g;
    ustar_ = u;
    // Not in thin water, whose sheet the bed's friction shapes.
    const auto deep = [&](int i) { return wet_[i] && h_[i] >= thin_column * dx; };
    // Velocity through the layer interfaces relative to them, from the layer continuity
    // dh_k/dt + d(h_k u_k)/dx + omega_{k+1} - omega_k = 0 with equidistant layers
    // (dh_k/dt = dh/dt / K) and omega = 0 at the bed and the surface (Zijlema & Stelling 2005).
    omega_.assign((size_t)n * (K + 1), 0.0);
    if (K > 1) {
        for (int i = 0; i < n; ++i) {
            const double* uw = &u[(size_t)i * K];
            const double* ue = &u[(size_t)(i + 1) * K];
            double* om = &omega_[(size_t)i * (K + 1)];
            double mean = 0.0;  // K dx dh_k/dt = -(the mean of the layer flux differences)
            for (int k = 0; k < K; ++k) {
                om[k + 1] = hface_[i + 1] * ue[k] - hface_[i] * uw[k];  // held until the sum
                mean += om[k + 1];
            }
            mean /= K;
            for (int k = 0; k < K; ++k) om[k + 1] = om[k] - (om[k + 1] - mean) / (K * dx);
            om[K] = 0.0;  // round-off
        }
    }
    // Momentum with the surface gradient at t^n (the level is updated after the pressure
    // correction) and momentum-conservative advection everywhere (DESIGN.md section 5). The
    // second-order upwind advective form it replaced gave lower Beji & Battjes correlations
    // (WG6-WG11: 0.878 0.690 0.925 0.884 0.921 0.889 against 0.894 0.717 0.938 0.902 0.936
    // 0.911) and slowed bores down.
    for (int j = 1; j < n; ++j) {
        if (!open_[j]) continue;  // closed faces stay at rest
        for (int k = 0; k < K; ++k) {
            const size_t f = (size_t)j * K + k;
            const double uf = u[f];
            double adv = conservative_advection(j, k);
            // Vertical advection omega du/dsigma across the layer interfaces, central:
            //   [omega_top (u_{k+1} - u_k) + omega_bot (u_k - u_{k-1})] / (2 h_k).
            // First-order upwind was measured too diffusive: a K = 3, kd = 7 standing wave lost
            // 1.65 % over 20 periods, and the Beji & Battjes correlations fell by up to 0.017.
            if (K > 1 && !hydro_[j - 1] && !hydro_[j]) {
                const size_t ca = (size_t)(j - 1) * (K + 1), cb = (size_t)j * (K + 1);
                const double ot = 0.5 * (omega_[ca + k + 1] + omega_[cb + k + 1]);
                const double ob = 0.5 * (omega_[ca + k] + omega_[cb + k]);
                const double up = k < K - 1 ? 0.5 * ot * (u[f + 1] - uf) : 0.0;
                const double down = k > 0 ? 0.5 * ob * (uf - u[f - 1]) : 0.0;
                adv += (up + down) * K / std::max(hface_[j], p_.min_depth);
            }
            ustar_[f] = uf - dt * (adv + g * (zeta[j] - zeta[j - 1]) / dx);
        }
        // Manning friction on the bed layer, implicit: tau/rho = g n^2 |u| u / h^(1/3) over h/K.
        if (p_.manning > 0.0) {
            const size_t f = (size_t)j * K;
            const double hf = std::max(0.5 * (h_[j - 1] + h_[j]), 1e-6);
            const double cf = g * p_.manning * p_.manning / std::cbrt(hf);
            ustar_[f] /= 1.0 + dt * cf * std::fabs(ustar_[f]) * K / hf;
        }
        if (p_.vertical_mixing && deep(j - 1) && deep(j)) mix_vertically(j, dt);
    }
    // Slope terms u_m dz_m/dx of omega at every interface, from the predictor velocities.
    for (int i = 0; i < n; ++i) {
        const int il = std::max(i - 1, 0), ir = std::min(i + 1, n - 1);
        // z_m(ir) - z_m(il) = (d_il - d_ir) + m (h_ir - h_il) / K over the centred distance.
        const double inv = 1.0 / ((ir - il) * p_.dx);
        const double dbed = (depth[il] - depth[ir]) * inv, dlayer = (h_[ir] - h_[il]) / K * inv;
        const double* uw = &ustar_[(size_t)i * K];
        const double* ue = &ustar_[(size_t)(i + 1) * K];
        for (int m = 0; m <= K; ++m) {
            const int kb = std::max(m - 1, 0), kt = std::min(m, K - 1);
            const double uc = 0.25 * (uw[kb] + uw[kt] + ue[kb] + ue[kt]);
            slope_u_[(size_t)i * (K + 1) + m] = uc * (dbed + m * dlayer);
        }
    }
}

// u_k <- u_k + dt/dz (tau_{k+1} - tau_k) at face j, tau_m = nu_m (u_m - u_{m-1}) / dz at the
// interfaces m = 1..K-1 (no stress through the surface; the bed's is the friction above),
// solved for the new u (Thomas algorithm) with nu_m = l_m^2 |omega_m| from the predictor's
// velocities, omega = du/dz - dw/dx the vorticity at the face's interface: the layers' sum,
// so the depth-mean velocity, is unchanged.
void WaveModel::mix_vertically(int j, double dt) {
    const int K = p_.layers;
    if (K < 2) return;
    const double h = hface_[j];  // an open face's: above min_depth
    double* uk = &ustar_[(size_t)j * K];
    const double* w_a = &w[(size_t)(j - 1) * (K + 1)];
    const double* w_b = &w[(size_t)j * (K + 1)];
    const double inv_dz = K / h, inv_dx = 1.0 / p_.dx;
    // a_m = dt nu_m / dz^2 = dt (l_m / dz)^2 |omega_m|, l_m / dz independent of h.
    double a[max_mixing_layers + 1], c[max_mixing_layers], d[max_mixing_layers];
    a[0] = a[K] = 0.0;
    for (int m = 1; m < K; ++m) {
        const double vorticity = (uk[m] - uk[m - 1]) * inv_dz - (w_b[m] - w_a[m]) * inv_dx;
        a[m] = dt * mixing_length2_[m] * std::fabs(vorticity);
    }
    // Row k: -a_k u_{k-1} + (1 + a_k + a_{k+1}) u_k - a_{k+1} u_{k+1} = u*_k.
    double prev_c = 0.0, prev_d = 0.0;
    for (int k = 0; k < K; ++k) {
        const double denom = 1.0 + a[k] + a[k + 1] - a[k] * prev_c;
        c[k] = a[k + 1] / denom;
        d[k] = (uk[k] + a[k] * prev_d) / denom;
        prev_c = c[k];
        prev_d = d[k];
    }
    uk[K - 1] = d[K - 1];
    for (int k = K - 2; k >= 0; --k) uk[k] = d[k] + c[k] * uk[k + 1];
}

// Momentum-conservative advection at face j, layer k (Stelling & Duinmeijer 2003):
//   u du/dx = [qc_R u_R - qc_L u_L - u_j (qc_R - qc_L)] / (dx hbar_j),
// qc the layer discharge h_k u at the cell centres either side (mean of their two faces), u_L,
// u_R the velocity at each centre from its upwind face, limited second order (limited_upwind:
// first order it took 0.6 of the 1.6 % above), hbar_j the mean layer thickness of the two cells.
// Across a bore it conserves momentum (the hydraulic-jump speed), where the advective form
// conserves energy and so slows the bore down.
double WaveModel::conservative_advection(int j, int k) const {
    const int K = p_.layers, n = p_.nx;
    auto vel = [&](int face) { return u[(size_t)std::clamp(face, 0, n) * K + k]; };
    auto disch = [&](int face) { return hface_[std::clamp(face, 0, n)] / K * vel(face); };
    const double qc_l = 0.5 * (disch(j - 1) + disch(j)), qc_r = 0.5 * (disch(j) + disch(j + 1));
    const double u_l = qc_l > 0.0 ? limited_upwind(vel(j - 1), vel(j - 2), vel(j))
                                  : limited_upwind(vel(j), vel(j + 1), vel(j - 1));
    const double u_r = qc_r > 0.0 ? limited_upwind(vel(j), vel(j - 1), vel(j + 1))
                                  : limited_upwind(vel(j + 1), vel(j + 2), vel(j));
    const double hbar = std::max(0.5 * (h_[j - 1] + h_[j]) / K, p_.min_depth);
    return (qc_r * u_r - qc_l * u_l - vel(j) * (qc_r - qc_l)) / (p_.dx * hbar);
}

void WaveModel::subtract_pressure_gradient(const std::vector<double>& qv, double dt,
                                           std::vector<double>& uo) const {
    const int K = p_.layers, n = p_.nx;
    const double dx = p_.dx;
    for (int j = 1; j < n; ++j) {
        if (!nh_face_[j]) continue;
        const int a = j - 1, b = j;
        const double hka = h_[a] / K, hkb = h_[b] / K;
        for (int k = 0; k < K; ++k) {
            const double qa0 = qv[(size_t)a * (K + 1) + k], qa1 = qv[(size_t)a * (K + 1) + k + 1];
            const double qb0 = qv[(size_t)b * (K + 1) + k], qb1 = qv[(size_t)b * (K + 1) + k + 1];
            const double za0 = -depth[a] + k * hka, zb0 = -depth[b] + k * hkb;
            const double za1 = za0 + hka, zb1 = zb0 + hkb;
            const double g = (hkb * 0.5 * (qb0 + qb1) - hka * 0.5 * (qa0 + qa1)) / dx -
                             0.5 * (qa1 + qb1) * (zb1 - za1) / dx +
                             0.5 * (qa0 + qb0) * (zb0 - za0) / dx;
            uo[(size_t)j * K + k] -= dt * g / (0.5 * (hka + hkb));
        }
    }
}

void WaveModel::corrected_velocities(const std::vector<double>* qv, double dt,
                                     std::vector<double>& uo, std::vector<double>& wo) const {
    const int K = p_.layers, n = p_.nx;
    // Velocities corrected with the non-hydrostatic pressure gradient (interior faces).
    uo = ustar_;
    if (qv != nullptr) subtract_pressure_gradient(*qv, dt, uo);
    // Vertical velocities: kinematic bed condition, then the Keller box layer by layer upwards.
    for (int i = 0; i < n; ++i) {
        const size_t c = (size_t)i * (K + 1);
        const double hk = h_[i] / K;
        wo[c] = slope_u_[c];
        if (!wet_[i]) {
            for (int k = 0; k < K; ++k) wo[c + k + 1] = 0.0;
            continue;
        }
        for (int k = 0; k < K; ++k) {
            const double dq = qv != nullptr ? (*qv)[c + k + 1] - (*qv)[c + k] : 0.0;
            wo[c + k + 1] = w_old_[c + k + 1] + w_old_[c + k] - 2.0 * dt * dq / hk - wo[c + k];
        }
    }
}

void WaveModel::continuity_residual(const std::vector<double>* qv, const std::vector<double>& uo,
                                    const std::vector<double>& wo, std::vector<double>& r) const {
    const int K = p_.layers, n = p_.nx;
    const double dx = p_.dx;
    // Layer continuity residual; a dry or breaking column's equation is q = 0.
    for (int i = 0; i < n; ++i) {
        const size_t c = (size_t)i * (K + 1);
        if (hydro_[i]) {
            for (int k = 0; k < K; ++k) r[(size_t)i * K + k] = qv != nullptr ? (*qv)[c + k] : 0.0;
            continue;
        }
        for (int k = 0; k < K; ++k) {
            const double flux = (hface_[i + 1] * uo[(size_t)(i + 1) * K + k] -
                                 hface_[i] * uo[(size_t)i * K + k]) / (K * dx);
            r[(size_t)i * K + k] = flux + (wo[c + k + 1] - slope_u_[c + k + 1]) -
                                   (wo[c + k] - slope_u_[c + k]);
        }
    }
}

void WaveModel::assemble(double dt) {
    // The matrix of the affine map q -> layer-continuity residual (corrected_velocities() and
    // continuity_residual() differentiated): the vertical velocities see q through the
    // Keller-box recursion within the column, the horizontal fluxes through u = u* - dt P(q)
    // at each face, which couples the face's two cells with opposite signs.
    const int K = p_.layers, n = p_.nx;
    const double dx = p_.dx;
    A_.clear();
    // Column part: the Keller box gives w_m = sum_l (2 dt / h_k) C_ml q_l with a fixed pattern
    // C (C_0l = 0, C_{k+1,l} = -C_kl - [l = k+1] + [l = k]); row k holds w_{k+1} - w_k.
    keller_.assign((size_t)(K + 1) * K, 0.0);
    for (int k = 0; k < K; ++k)
        for (int l = 0; l < K; ++l)
            keller_[(size_t)(k + 1) * K + l] = -keller_[(size_t)k * K + l] -
                                               (l == k + 1 ? 1.0 : 0.0) + (l == k ? 1.0 : 0.0);
    for (int i = 0; i < n; ++i) {
        double* diag = A_.block(i, 0);
        if (hydro_[i]) {
            for (int k = 0; k < K; ++k) diag[k * K + k] = 1.0;
            continue;
        }
        const double scale = 2.0 * dt * K / h_[i];
        for (int k = 0; k < K; ++k)
            for (int l = 0; l < K; ++l)
                diag[k * K + l] += scale * (keller_[(size_t)(k + 1) * K + l] -
                                            keller_[(size_t)k * K + l]);
    }
    // Face part: d(flux_k)/dq of cell a = j - 1 (face j is its east face) and, negated, of
    // cell b = j (its west face).
    for (int j = 1; j < n; ++j) {
        if (!nh_face_[j]) continue;  // prescribed, closed or next to a dry cell
        const int a = j - 1, b = j;
        const double hka = h_[a] / K, hkb = h_[b] / K, hf = 0.5 * (hka + hkb);
        const double base = -dt * hface_[j] / (K * dx * dx * hf);
        // Row blocks of cell a (columns a, b) and of cell b (columns a, b); null: q = 0 row.
        double* aa = hydro_[a] ? nullptr : A_.block(a, 0);
        double* ab = hydro_[a] ? nullptr : A_.block(a, 1);
        double* ba = hydro_[b] ? nullptr : A_.block(b, -1);
        double* bb = hydro_[b] ? nullptr : A_.block(b, 0);
        for (int k = 0; k < K; ++k) {
            const double dz0 = k * (hkb - hka) - (depth[b] - depth[a]);  // zb0 - za0
            const double dz1 = dz0 + (hkb - hka);                          // zb1 - za1
            // Coefficients of q_{a,k}, q_{a,k+1}, q_{b,k}, q_{b,k+1}; q = 0 at the surface.
            const double va0 = base * (-0.5 * hka + 0.5 * dz0), va1 = base * (-0.5 * hka - 0.5 * dz1);
            const double vb0 = base * (0.5 * hkb + 0.5 * dz0), vb1 = base * (0.5 * hkb - 0.5 * dz1);
            const int r = k * K + k;
            const bool top = k + 1 == K;
            if (aa != nullptr) {
                aa[r] += va0;
                ab[r] += vb0;
                if (!top) aa[r + 1] += va1, ab[r + 1] += vb1;
            }
            if (bb != nullptr) {
                ba[r] -= va0;
                bb[r] -= vb0;
                if (!top) ba[r + 1] -= va1, bb[r + 1] -= vb1;
            }
        }
    }
}

void WaveModel::solve_pressure(double dt) {
    const int K = p_.layers, n = p_.nx;
    const size_t nr = (size_t)n * K;
    w_old_ = w;
    advect_vertical_velocity(dt);
    r0_.resize(nr);
    ubuf_.resize(u.size());
    wbuf_.resize(w.size());
    // The constant part of the affine system: the residual at q = 0.
    corrected_velocities(nullptr, dt, ubuf_, wbuf_);
    continuity_residual(nullptr, ubuf_, wbuf_, r0_);

    assemble(dt);
    rhs_.resize(nr);
    for (size_t r = 0; r < nr; ++r) rhs_[r] = -r0_[r];
    A_.solve(rhs_);
    for (int i = 0; i < n; ++i) {
        for (int m = 0; m < K; ++m) q[(size_t)i * (K + 1) + m] = rhs_[(size_t)i * K + m];
        q[(size_t)i * (K + 1) + K] = 0.0;
    }
    corrected_velocities(&q, dt, u, w);
}

// Advection of the vertical velocity, explicit, into the Keller box's old level w_old_:
//   Dw/Dt = dw/dt|_sigma + u dw/dx|_sigma + omega dw/dz  (sigma coordinates, omega relative to
// the moving interface as in the layer continuity; the vertical momentum equation of
// Zijlema, Stelling & Smit 2011), at every interface of the columns whose stencil is
// non-hydrostatic. u is the mean of the four faces and layers around the interface (the
// slope terms' own), the horizontal derivative the difference of the limited upwind face
// values (as u's advection), the vertical one central (omega = 0 at the bed and the surface;
// first-order upwind there: the steep wave's first harmonic +1.2 % over 18 m against +0.8 %,
// Beji & Battjes +29 % at WG11 against +21 %).
// Without it (issue 31): a standing wave a = 0.07 m in a closed basin on 0.66 m lost 38 % of its
// amplitude in 60 s (now 1.9 %), a progressive H 0.15 m, T 2 s wave's bound second harmonic
// was 0.87 of Stokes' (now 0.99), and the Beji & Battjes correlations behind the bar were
// 0.69-0.93 (now 0.84-0.99).
void WaveModel::advect_vertical_velocity(double dt) {
    const int K = p_.layers, n = p_.nx;
    const size_t S = (size_t)K + 1;
    const double dx = p_.dx;
    // w at every face and interface from the face's upwind side (its velocity there the mean
    // of the layers around the interface); beyond the generating boundary the incident wave
    // goes on, w extrapolated linearly (held constant there, the steep wave got a free second
    // harmonic of 0.07 of the bound one rather than 0.05); at the east end constant.
    auto wv = [&](int c, size_t m) {
        return c < 0 && n > 1 ? w[m] + c * (w[S + m] - w[m])
                              : w[(size_t)std::min(c, n - 1) * S + m];
    };
    w_face_.resize((size_t)(n + 1) * S);
    for (int j = 0; j <= n; ++j) {
        const double* uf = &u[(size_t)j * K];
        for (size_t m = 0; m < S; ++m) {
            const int kb = std::max((int)m - 1, 0), kt = std::min((int)m, K - 1);
            w_face_[(size_t)j * S + m] =
                uf[kb] + uf[kt] > 0.0 ? limited_upwind(wv(j - 1, m), wv(j - 2, m), wv(j, m))
                                      : limited_upwind(wv(j, m), wv(j + 1, m), wv(j - 1, m));
        }
    }
    // The whole stencil non-hydrostatic: a breaking, dry or thin column's w (its Keller box
    // without pressure) fed into its neighbours' advection blew the surf zone of a 1:50
    // foreshore up (validation/foreshore).
    for (int i = 0; i < n; ++i) {
        bool stencil = true;
        for (int c = std::max(i - 2, 0); c <= std::min(i + 2, n - 1); ++c) stencil &= !hydro_[c];
        if (!stencil) continue;
        const double* uw = &u[(size_t)i * K];
        const double* ue = &u[(size_t)(i + 1) * K];
        const double* wc = &w[(size_t)i * S];
        const double* west = &w_face_[(size_t)i * S];
        const double* east = &w_face_[(size_t)(i + 1) * S];
        const double dz = h_[i] / K;
        for (size_t m = 0; m < S; ++m) {
            const int kb = std::max((int)m - 1, 0), kt = std::min((int)m, K - 1);
            const double uc = 0.25 * (uw[kb] + uw[kt] + ue[kb] + ue[kt]);
            double adv = uc * (east[m] - west[m]) / dx;
            if (m > 0 && m < S - 1)
                adv += omega_[(size_t)i * S + m] * (wc[m + 1] - wc[m - 1]) / (2.0 * dz);
            w_old_[(size_t)i * S + m] -= dt * adv;
        }
    }
}

}  // namespace hf
