// The SPH engine loop: sort, interaction pass (gather, parallel over particles), integrators.
#include "engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "boundary.hpp"
#include "integrate.hpp"
#include "interaction.hpp"

namespace hf {

Engine::Engine(const Params& params, Particles particles, int nbodies, int ntags)
    : p_(params), s_(std::move(particles)) {
    const size_t n = s_.size();
    if (s_.z.size() != n || s_.vx.size() != n || s_.vz.size() != n || s_.rho.size() != n ||
        s_.type.size() != n || s_.body.size() != n || s_.tag.size() != n || s_.id.size() != n)
        throw std::invalid_argument("particle arrays must all have the same length");
    // Verlet needs step n-1; at the start it equals step n. Symplectic overwrites these.
    if (s_.vx_prev.size() != n) s_.vx_prev = s_.vx;
    if (s_.vz_prev.size() != n) s_.vz_prev = s_.vz;
    if (s_.rho_prev.size() != n) s_.rho_prev = s_.rho;
    // No correction is known before the first pass.
    if (s_.bxx.size() != n) {
        s_.bxx.assign(n, 1.0f);
        s_.bxz.assign(n, 0.0f);
        s_.bzz.assign(n, 1.0f);
    }
    s_.x_prev.resize(n);
    s_.z_prev.resize(n);
    s_.ax.assign(n, 0.0f);
    s_.az.assign(n, 0.0f);
    s_.drho.assign(n, 0.0f);
    body_vel_.assign(std::max(nbodies, 1), {0.0f, 0.0f});
    tag_force_.assign(std::max(ntags, 0), {0.0, 0.0});
    grid_.setup(p_.xmin, p_.xmax, p_.zmin, p_.zmax, 2.0 * p_.h);
    cell_.resize(n);
    order_.resize(n);
    nstate_.resize(n);
    xf_.resize(n);
    zf_.resize(n);
    scratch_.resize(n * sizeof(double));
    // No forces are known before the first pass: gravity alone sets the first dt.
    dt_next = variable_dt(std::sqrt((double)p_.gx * p_.gx + (double)p_.gz * p_.gz), 0.0, p_);
    sort();
}

int64_t Engine::count_fluid_beyond(double x_section, double z_min) const {
    const long n = (long)s_.size();
    int64_t count = 0;
#pragma omp parallel for schedule(static) reduction(+ : count)
    for (long i = 0; i < n; ++i)
        count += s_.type[i] == FLUID && s_.x[i] > x_section && s_.z[i] > z_min;
    return count;
}

void Engine::set_body_velocity(int body, float vx, float vz) {
    if (body <= 0 || body >= (int)body_vel_.size())
        throw std::out_of_range("body index out of range (body 0 is the fixed boundary)");
    body_vel_[body] = {vx, vz};
}

template <class T>
void Engine::permute(std::vector<T>& v, size_t n) {
    T* tmp = reinterpret_cast<T*>(scratch_.data());
    const uint32_t* order = order_.data();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < (long)n; ++i) tmp[i] = v[order[i]];
    v.resize(n);
    std::memcpy(v.data(), tmp, n * sizeof(T));
}

void Engine::sort() {
    const long n = (long)s_.size();
    const uint32_t excluded = (uint32_t)grid_.ncells();
    int64_t bad_finite = 0, bad_density = 0, outside = 0;

    // Cell of each particle; invalid fluid goes to the excluded bucket.
#pragma omp parallel for schedule(static) reduction(+ : bad_finite, bad_density, outside)
    for (long i = 0; i < n; ++i) {
        const bool finite = std::isfinite(s_.x[i]) && std::isfinite(s_.z[i]) &&
                            std::isfinite(s_.vx[i]) && std::isfinite(s_.vz[i]) &&
                            std::isfinite(s_.rho[i]);
        uint32_t c = finite ? grid_.cell_of(s_.x[i], s_.z[i]) : excluded;
        if (!finite) {
            ++bad_finite;
        } else if (c == excluded) {
            ++outside;
        } else if (s_.type[i] == FLUID && (s_.rho[i] < p_.rho_min || s_.rho[i] > p_.rho_max)) {
            c = excluded;
            ++bad_density;
        }
        cell_[i] = c;
    }
    removed_.non_finite += bad_finite;
    removed_.out_of_domain += outside;
    removed_.density_out_of_range += bad_density;

    // Stable counting sort by cell.
    std::vector<uint32_t>& begin = grid_.begin;
    std::fill(begin.begin(), begin.end(), 0u);
    for (long i = 0; i < n; ++i) ++begin[cell_[i] + 1];
    for (size_t c = 1; c < begin.size(); ++c) begin[c] += begin[c - 1];
    count_.assign(begin.begin(), begin.end() - 1);
    for (long i = 0; i < n; ++i) order_[count_[cell_[i]]++] = (uint32_t)i;

    const size_t kept = begin[excluded];
    permute(s_.x, kept);
    permute(s_.z, kept);
    permute(s_.x_prev, kept);
    permute(s_.z_prev, kept);
    permute(s_.vx, kept);
    permute(s_.vz, kept);
    permute(s_.rho, kept);
    permute(s_.vx_prev, kept);
    permute(s_.vz_prev, kept);
    permute(s_.rho_prev, kept);
    permute(s_.bxx, kept);
    permute(s_.bxz, kept);
    permute(s_.bzz, kept);
    permute(s_.id, kept);
    permute(s_.type, kept);
    permute(s_.body, kept);
    permute(s_.tag, kept);
    // The sorted cell numbers, for the neighbour search of each particle. Gathered out of place
    // like the state: in place, a particle that moved to a later cell read the overwritten entry
    // of an earlier one and searched around the wrong cell for that pass, missing neighbours.
    permute(cell_, kept);
    order_.resize(kept);
    s_.ax.resize(kept);
    s_.az.resize(kept);
    s_.drho.resize(kept);
    nstate_.resize(kept);
    xf_.resize(kept);
    zf_.resize(kept);
}

Engine::PassMax Engine::interact() {
    const long n = (long)s_.size();
    const PairConstants c = make_pair_constants(p_);
    const float mass_fluid = p_.mass_fluid, mass_bound = p_.mass_bound;
    const float gx = p_.gx, gz = p_.gz;

    // Pressure from the EOS once per particle, packed with velocity and density for the pair loop;
    // float positions relative to the grid for the cheap support test of candidates (accepted
    // pairs take their distance from the double positions).
    const double gx0 = grid_.x0, gz0 = grid_.z0;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
        const float rho = s_.rho[i];
        const float p = tait_pressure(rho, p_.rho0, p_.B);
        nstate_[i] = {s_.vx[i], s_.vz[i], rho, 1.0f / rho, p,
                      p * s_.bxx[i], p * s_.bxz[i], p * s_.bzz[i]};
        xf_[i] = (float)(s_.x[i] - gx0);
        zf_[i] = (float)(s_.z[i] - gz0);
    }

    const double* x = s_.x.data();
    const double* z = s_.z.data();
    const float* xf = xf_.data();
    const float* zf = zf_.data();
    const uint8_t* type = s_.type.data();
    const NeighbourState* ns = nstate_.data();
    const uint32_t* begin = grid_.begin.data();
    const int nx = grid_.nx, nz = grid_.nz;
    double force2_max = 0.0, visc_max = 0.0;
    const bool kgc = p_.gradient_correction == GRADIENT_KGC;

    // Gather: each particle sums over its neighbours; fluid-fluid and fluid-boundary pairs only.
    // The particle itself is not skipped: its pair terms are exactly zero (r_ab = v_ab = 0).
#pragma omp parallel for schedule(dynamic, 512) reduction(max : force2_max, visc_max)
    for (long a = 0; a < n; ++a) {
        const double xa = x[a], za = z[a];
        const float xfa = xf[a], zfa = zf[a];
        const NeighbourState sa = ns[a];
        const bool fluid_a = type[a] == FLUID;
        const int cx = (int)(cell_[a] % nx), cz = (int)(cell_[a] / nx);
        PairSums sums{};
        for (int row = std::max(cz - 1, 0); row <= std::min(cz + 1, nz - 1); ++row) {
            const uint32_t b0 = begin[row * nx + std::max(cx - 1, 0)];
            const uint32_t b1 = begin[row * nx + std::min(cx + 1, nx - 1) + 1];
            for (uint32_t b = b0; b < b1; ++b) {
                const float fx = xfa - xf[b], fz = zfa - zf[b];
                if (fx * fx + fz * fz >= c.support2) continue;
                const bool fluid_b = type[b] == FLUID;
                if (!fluid_a && !fluid_b) continue;
                const float dx = (float)(xa - x[b]), dz = (float)(za - z[b]);
                const float r2 = dx * dx + dz * dz;
                add_pair(dx, dz, r2, sa, ns[b], fluid_b ? mass_fluid : mass_bound,
                         fluid_a && fluid_b, c, sums);
            }
        }
        s_.ax[a] = sums.ax;
        s_.az[a] = sums.az;
        s_.drho[a] = sums.drho;
        // This pass's matrix corrects the next pass (half a step later: positions move by
        // 1e-3 dp in between), so the correction needs no neighbour loop of its own.
        if (kgc && fluid_a) set_correction(sums.m, s_.bxx[a], s_.bxz[a], s_.bzz[a]);
        if (fluid_a) {
            const double fx = sums.ax + gx, fz = sums.az + gz;
            force2_max = std::max(force2_max, fx * fx + fz * fz);
            visc_max = std::max(visc_max, (double)sums.visc_max);
        }
    }
    return {std::sqrt(force2_max), visc_max};
}

double Engine::next_dt(const PassMax& m) {
    const double dt = variable_dt(m.force, m.visc, p_);
    if (dt >= p_.dtmin) return dt;
    ++dt_clamped;
    return p_.dtmin;
}

void Engine::step_symplectic() {
    const Params p = p_;
    const double dt = dt_next;
    sort();
    const double dt_predictor = next_dt(interact());
    const float hdt = (float)(0.5 * dt);
    const long n = (long)s_.size();

    // Predictor: half step from n to n+1/2 with the derivatives at n.
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
        s_.x_prev[i] = s_.x[i];
        s_.z_prev[i] = s_.z[i];
        s_.vx_prev[i] = s_.vx[i];
        s_.vz_prev[i] = s_.vz[i];
        s_.rho_prev[i] = s_.rho[i];
        if (s_.type[i] == FLUID) {
            s_.rho[i] += hdt * s_.drho[i];
            s_.vx[i] += hdt * (s_.ax[i] + p.gx);
            s_.vz[i] += hdt * (s_.az[i] + p.gz);
            s_.x[i] += hdt * s_.vx_prev[i];
            s_.z[i] += hdt * s_.vz_prev[i];
        } else {
            s_.rho[i] = boundary_density(s_.rho[i] + hdt * s_.drho[i], p.rho0);
            if (s_.body[i] > 0) {
                const auto v = body_vel_[s_.body[i]];
                s_.vx[i] = v[0];
                s_.vz[i] = v[1];
                s_.x[i] += hdt * v[0];
                s_.z[i] += hdt * v[1];
            }
        }
    }

    // Corrector: full step from n with the derivatives at n+1/2.
    sort();
    const double dt_corrector = next_dt(interact());
    // As DualSPHysics: the next step's dt is the smaller of the two passes' limits, so it is
    // known before that step starts (moving bodies can then be driven exactly).
    dt_next = std::min(dt_predictor, dt_corrector);
    const long m = (long)s_.size();
    const float fdt = (float)dt;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < m; ++i) {
        const float rho_new = symplectic_corrected_density(s_.rho_prev[i], s_.rho[i], s_.drho[i], fdt);
        if (s_.type[i] == FLUID) {
            s_.rho[i] = rho_new;
            s_.vx[i] = s_.vx_prev[i] + fdt * (s_.ax[i] + p.gx);
            s_.vz[i] = s_.vz_prev[i] + fdt * (s_.az[i] + p.gz);
            s_.x[i] = s_.x_prev[i] + dt * 0.5 * ((double)s_.vx[i] + s_.vx_prev[i]);
            s_.z[i] = s_.z_prev[i] + dt * 0.5 * ((double)s_.vz[i] + s_.vz_prev[i]);
        } else {
            s_.rho[i] = boundary_density(rho_new, p.rho0);
            if (s_.body[i] > 0) {
                s_.x[i] = s_.x_prev[i] + dt * (double)s_.vx[i];
                s_.z[i] = s_.z_prev[i] + dt * (double)s_.vz[i];
            }
        }
    }
    last_dt_ = dt;
}

void Engine::step_verlet() {
    const Params p = p_;
    const double dt = dt_next;
    sort();
    dt_next = next_dt(interact());
    const float fdt = (float)dt;
    const bool euler = p.verlet_steps > 0 && nstep % p.verlet_steps == 0 && nstep > 0;
    const long n = (long)s_.size();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
        const float rho_base = euler ? s_.rho[i] : s_.rho_prev[i];
        const float rho_new = rho_base + (euler ? fdt : 2.0f * fdt) * s_.drho[i];
        s_.rho_prev[i] = s_.rho[i];
        if (s_.type[i] == FLUID) {
            const float ax = s_.ax[i] + p.gx, az = s_.az[i] + p.gz;
            const float vx_base = euler ? s_.vx[i] : s_.vx_prev[i];
            const float vz_base = euler ? s_.vz[i] : s_.vz_prev[i];
            s_.x[i] += dt * s_.vx[i] + 0.5 * dt * dt * ax;
            s_.z[i] += dt * s_.vz[i] + 0.5 * dt * dt * az;
            s_.vx_prev[i] = s_.vx[i];
            s_.vz_prev[i] = s_.vz[i];
            s_.vx[i] = vx_base + (euler ? fdt : 2.0f * fdt) * ax;
            s_.vz[i] = vz_base + (euler ? fdt : 2.0f * fdt) * az;
            s_.rho[i] = rho_new;
        } else {
            s_.rho[i] = boundary_density(rho_new, p.rho0);
            if (s_.body[i] > 0) {
                const auto v = body_vel_[s_.body[i]];
                s_.vx_prev[i] = s_.vx[i];
                s_.vz_prev[i] = s_.vz[i];
                s_.vx[i] = v[0];
                s_.vz[i] = v[1];
                s_.x[i] += dt * v[0];
                s_.z[i] += dt * v[1];
            }
        }
    }
    last_dt_ = dt;
}

void Engine::accumulate_tag_forces() {
    for (auto& f : tag_force_) f = {0.0, 0.0};
    const size_t n = s_.size();
    const int ntags = (int)tag_force_.size();
    for (size_t i = 0; i < n; ++i) {
        const int t = s_.tag[i];
        if (t < 0 || t >= ntags) continue;
        tag_force_[t][0] += (double)p_.mass_bound * s_.ax[i];
        tag_force_[t][1] += (double)p_.mass_bound * s_.az[i];
    }
}

// Symplectic restarts from the end-of-step velocity, so damping it is enough; Verlet's leapfrog
// also steps from v^{n-1}, which is damped alike so that the two chains stay consistent.
void Engine::apply_damping(double dt) {
    if (damping_.empty()) return;
    const long n = (long)s_.size();
    const bool both = p_.integrator == VERLET;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
        if (s_.type[i] != FLUID) continue;
        float f = 1.0f;
        for (const DampingZone& zone : damping_) f *= damping_factor(s_.x[i], s_.z[i], dt, zone);
        if (f == 1.0f) continue;
        s_.vx[i] *= f;
        s_.vz[i] *= f;
        if (both) {
            s_.vx_prev[i] *= f;
            s_.vz_prev[i] *= f;
        }
    }
}

double Engine::step() {
    if (p_.integrator == VERLET)
        step_verlet();
    else
        step_symplectic();
    apply_damping(last_dt_);
    accumulate_tag_forces();
    time += last_dt_;
    ++nstep;
    return last_dt_;
}

void Engine::sample(const double* px, const double* pz, size_t npoints, float* out) {
    sort();
    const Params p = p_;
    const float support2 = 4.0f * p.h * p.h;
    const int nx = grid_.nx, nz = grid_.nz;
    const uint32_t* begin = grid_.begin.data();
#pragma omp parallel for schedule(dynamic, 16)
    for (long k = 0; k < (long)npoints; ++k) {
        const int cx = (int)std::floor((px[k] - grid_.x0) / grid_.size);
        const int cz = (int)std::floor((pz[k] - grid_.z0) / grid_.size);
        float sw = 0.0f, su = 0.0f, sv = 0.0f, sp = 0.0f;
        for (int row = std::max(cz - 1, 0); row <= std::min(cz + 1, nz - 1); ++row) {
            const int c_lo = std::max(cx - 1, 0), c_hi = std::min(cx + 1, nx - 1);
            if (c_lo > c_hi) continue;
            for (uint32_t b = begin[row * nx + c_lo]; b < begin[row * nx + c_hi + 1]; ++b) {
                if (s_.type[b] != FLUID) continue;
                const float dx = (float)(px[k] - s_.x[b]), dz = (float)(pz[k] - s_.z[b]);
                const float r2 = dx * dx + dz * dz;
                if (r2 >= support2) continue;
                const float vw = p.mass_fluid / s_.rho[b] *
                                 wendland_w(std::sqrt(r2) / p.h, p.kernel_alpha);
                sw += vw;
                su += vw * s_.vx[b];
                sv += vw * s_.vz[b];
                // Each particle's pressure carried to the point along the hydrostatic gradient,
                // p_b + rho_b g.(x_k - x_b) (Adami, Hu & Adams 2012, JCP 231, eq. 27, with the
                // point at rest): a point near a wall or the surface sees neighbours on one side
                // only, whose Shepard centroid is off the point by up to a dp or so.
                sp += vw * (tait_pressure(s_.rho[b], p.rho0, p.B) +
                            s_.rho[b] * (p.gx * dx + p.gz * dz));
            }
        }
        out[4 * k + 0] = sw;
        out[4 * k + 1] = su;
        out[4 * k + 2] = sv;
        out[4 * k + 3] = sp;
    }
}

size_t Engine::bytes_per_particle() const {
    const size_t n = std::max<size_t>(s_.size(), 1);
    size_t bytes = 0;
    bytes += (s_.x.capacity() + s_.z.capacity() + s_.x_prev.capacity() + s_.z_prev.capacity()) * 8;
    bytes += (s_.vx.capacity() + s_.vz.capacity() + s_.rho.capacity() + s_.vx_prev.capacity() +
              s_.vz_prev.capacity() + s_.rho_prev.capacity() + s_.ax.capacity() +
              s_.az.capacity() + s_.drho.capacity() + s_.bxx.capacity() + s_.bxz.capacity() +
              s_.bzz.capacity()) * 4;
    bytes += s_.id.capacity() * 4 + s_.type.capacity() + (s_.body.capacity() + s_.tag.capacity()) * 2;
    bytes += (cell_.capacity() + order_.capacity() + count_.capacity() + grid_.begin.capacity()) * 4;
    bytes += scratch_.capacity() + nstate_.capacity() * sizeof(NeighbourState) +
             (xf_.capacity() + zf_.capacity()) * 4;
    return bytes / n;
}

}  // namespace hf
