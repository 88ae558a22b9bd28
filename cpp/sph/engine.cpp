// The SPH engine loop: sort, interaction pass (each pair once, parallel over column blocks),
// integrators.
#include "engine.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "integrate.hpp"
#include "passes.hpp"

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
    body_vel_.assign(std::max(nbodies, 1), BodyVelocity{0.0f, 0.0f});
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
    body_vel_[body] = BodyVelocity{vx, vz};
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

// A particle's pairs reach from one column left to one right of its own, so blocks of
// BLOCK_COLUMNS >= 2 columns two blocks apart never add to the same particle.
constexpr int BLOCK_COLUMNS = 4;

// The pair-once pass over the particles of column block k; returns the largest viscous term.
static inline float interact_block(int k, const InteractionView& in, const CellView& g,
                                   const PairConstants& c, const SumsView& acc) {
    const int c0 = k * BLOCK_COLUMNS, c1 = std::min(c0 + BLOCK_COLUMNS, g.nx);
    float visc = 0.0f;
    for (int row = 0; row < g.nz; ++row) {
        const uint32_t a1 = g.begin[row * g.nx + c1];
        for (uint32_t a = g.begin[row * g.nx + c0]; a < a1; ++a)
            visc = std::max(visc, interact_forward(a, in, g, c, acc));
    }
    return visc;
}

// The same compiled for AVX2 and FMA, with the pair physics inlined into it (flatten), run
// where the CPU has them (checked once): the pass is about 1.2x faster so (benchmarks/README.md,
// Wave #1 at one thread) and the package still runs on any x86-64. Fused multiply-adds round
// differently, at float rounding per pair.
#if defined(__GNUC__) && defined(__x86_64__)
__attribute__((target("avx2,fma"), flatten)) static float interact_block_avx2(
    int k, const InteractionView& in, const CellView& g, const PairConstants& c,
    const SumsView& acc) {
    return interact_block(k, in, g, c, acc);
}

using BlockPass = float (*)(int, const InteractionView&, const CellView&, const PairConstants&,
                            const SumsView&);

static BlockPass block_pass_for_this_cpu() {
    __builtin_cpu_init();
    const bool avx2_fma = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    return avx2_fma ? interact_block_avx2 : interact_block;
}
#else
static BlockPass block_pass_for_this_cpu() { return interact_block; }
#endif

Engine::PassMax Engine::interact(bool gather) {
    const long n = (long)s_.size();
    const PairConstants c = make_pair_constants(p_);
    const ParticleView v = view_of(s_);
    const double gx0 = grid_.x0, gz0 = grid_.z0;
    const Params p = p_;
    // The pair-once pass adds into ax, az, drho and (with the correction) into M, kept where B
    // is: they start at zero, each set once B is packed into the neighbour state.
    const bool zero_sums = !gather;
    const bool zero_m = zero_sums && p.gradient_correction == GRADIENT_KGC;
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) {
        nstate_[i] = pack_neighbour_state(v, i, p);
        xf_[i] = (float)(s_.x[i] - gx0);
        zf_[i] = (float)(s_.z[i] - gz0);
        if (zero_sums) v.ax[i] = v.az[i] = v.drho[i] = 0.0f;
        if (zero_m) v.bxx[i] = v.bxz[i] = v.bzz[i] = 0.0f;
    }

    const InteractionView in{s_.x.data(), s_.z.data(), xf_.data(), zf_.data(),
                             s_.type.data(), nstate_.data(), cell_.data()};
    const CellView g = grid_.view();
    double force2_max = 0.0, visc_max = 0.0;
    if (gather) {
        // One particle at a time over all its neighbours, as a GPU kernel would.
#pragma omp parallel for schedule(dynamic, 512) reduction(max : force2_max, visc_max)
        for (long a = 0; a < n; ++a) {
            const PassLimits lim = interact_particle(a, in, g, c, v);
            force2_max = std::max(force2_max, lim.force2);
            visc_max = std::max(visc_max, lim.visc);
        }
        return {std::sqrt(force2_max), visc_max};
    }

    // Each pair once, into the zeroed sums; B is set again from M at the end.
    const SumsView acc{s_.ax.data(), s_.az.data(), s_.drho.data(),
                       s_.bxx.data(), s_.bxz.data(), s_.bzz.data()};
    // Blocks two apart never add to the same particle (interact_block): the even
    // blocks run in parallel, then the odd ones (dynamic scheduling, DESIGN.md section 3). Each
    // block runs in one thread in a fixed order, so the sums do not depend on the threads.
    const int nblocks = (g.nx + BLOCK_COLUMNS - 1) / BLOCK_COLUMNS;
    float visc_pairs = 0.0f;
    static const BlockPass block_pass = block_pass_for_this_cpu();
    for (int colour = 0; colour < 2; ++colour) {
#pragma omp parallel for schedule(dynamic, 1) reduction(max : visc_pairs)
        for (int k = colour; k < nblocks; k += 2)
            visc_pairs = std::max(visc_pairs, block_pass(k, in, g, c, acc));
    }
#pragma omp parallel for schedule(static) reduction(max : force2_max)
    for (long a = 0; a < n; ++a) {
        const PairSums sums{s_.ax[a], s_.az[a], s_.drho[a], 0.0f,
                            {s_.bxx[a], s_.bxz[a], s_.bzz[a]}};
        force2_max = std::max(force2_max, finish_particle(a, sums, s_.type[a] == FLUID, c, v));
    }
    return {std::sqrt(force2_max), (double)visc_pairs};
}

double Engine::next_dt(const PassMax& m) {
    const double dt = variable_dt(m.force, m.visc, p_);
    if (dt >= p_.dtmin) return dt;
    ++dt_clamped;
    return p_.dtmin;
}

StepConstants Engine::step_constants() const {
    return {p_.gx, p_.gz, p_.rho0, body_vel_.data()};
}

void Engine::step_symplectic() {
    const double dt = dt_next;
    sort();
    const double dt_predictor = next_dt(interact());
    const float hdt = (float)(0.5 * dt);
    const StepConstants c = step_constants();
    {
        const ParticleView v = view_of(s_);
        const long n = (long)s_.size();
#pragma omp parallel for schedule(static)
        for (long i = 0; i < n; ++i) symplectic_predict(v, i, hdt, c);
    }
    sort();
    const double dt_corrector = next_dt(interact());
    // As DualSPHysics: the next step's dt is the smaller of the two passes' limits, so it is
    // known before that step starts (moving bodies can then be driven exactly).
    dt_next = std::min(dt_predictor, dt_corrector);
    const ParticleView v = view_of(s_);
    const long m = (long)s_.size();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < m; ++i) symplectic_correct(v, i, dt, c);
    last_dt_ = dt;
}

void Engine::step_verlet() {
    const double dt = dt_next;
    sort();
    dt_next = next_dt(interact());
    const bool euler = p_.verlet_steps > 0 && nstep % p_.verlet_steps == 0 && nstep > 0;
    const StepConstants c = step_constants();
    const ParticleView v = view_of(s_);
    const long n = (long)s_.size();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) verlet_update(v, i, dt, euler, c);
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

int Engine::add_relaxation(double x0, double dx, std::vector<float> weight,
                           std::vector<float> bed, int nsig, double rate, bool vertical) {
    const size_t nx = weight.size();
    if (nx < 2 || bed.size() != nx || nsig < 2 || !(dx > 0.0))
        throw std::invalid_argument("relaxation zone: needs >= 2 nodes, as many bed levels, "
                                    ">= 2 sigma levels and dx > 0");
    ZoneTerm term;
    term.kind = ZONE_RELAXATION;
    term.target.nx = (int)nx;
    term.target.nsig = nsig;
    term.target.x0 = x0;
    term.target.dx = dx;
    term.target.rate = rate;
    term.target.vertical = vertical ? 1 : 0;
    terms_.push_back(term);
    RelaxationStore store{terms_.size() - 1, std::move(weight), std::move(bed), {}, {}, {}};
    store.eta.assign(2 * nx, 0.0f);
    store.u.assign(2 * nx * nsig, 0.0f);
    store.w.assign(2 * nx * nsig, 0.0f);
    relax_.push_back(std::move(store));
    return (int)relax_.size() - 1;
}

void Engine::set_relaxation_frames(int zone, double t0, double t1, std::vector<float> eta,
                                   std::vector<float> u, std::vector<float> w) {
    if (zone < 0 || zone >= (int)relax_.size())
        throw std::invalid_argument("set_relaxation_frames: no such relaxation zone");
    RelaxationStore& st = relax_[zone];
    if (eta.size() != st.eta.size() || u.size() != st.u.size() || w.size() != st.w.size())
        throw std::invalid_argument("set_relaxation_frames: eta needs 2 nx values, u and w "
                                    "2 nx nsig each");
    if (!(t1 > t0)) throw std::invalid_argument("set_relaxation_frames: needs t1 > t0");
    st.eta = std::move(eta);
    st.u = std::move(u);
    st.w = std::move(w);
    RelaxationTarget& r = terms_[st.term].target;
    r.t0 = t0;
    r.t1 = t1;
}

void Engine::run_zone_terms(double dt, double time_end) {
    if (terms_.empty()) return;
    for (RelaxationStore& st : relax_) {
        RelaxationTarget& r = terms_[st.term].target;
        r.weight = st.weight.data();
        r.bed = st.bed.data();
        r.eta = st.eta.data();
        r.u = st.u.data();
        r.w = st.w.data();
        r.time = time_end;
    }
    const ParticleView v = view_of(s_);
    const ZoneTerm* terms = terms_.data();
    const int nterms = (int)terms_.size();
    const bool both = p_.integrator == VERLET;
    const long n = (long)s_.size();
#pragma omp parallel for schedule(static)
    for (long i = 0; i < n; ++i) apply_zone_terms(v, i, terms, nterms, dt, both);
}

double Engine::step() {
    if (p_.integrator == VERLET)
        step_verlet();
    else
        step_symplectic();
    run_zone_terms(last_dt_, time + last_dt_);
    accumulate_tag_forces();
    time += last_dt_;
    ++nstep;
    return last_dt_;
}

void Engine::sample(const double* px, const double* pz, size_t npoints, float* out) {
    sort();
    const Params p = p_;
    const ParticleView v = view_of(s_);
    const CellView g = grid_.view();
#pragma omp parallel for schedule(dynamic, 16)
    for (long k = 0; k < (long)npoints; ++k) {
        const PointSums sums = sample_point(px[k], pz[k], v, g, p);
        out[4 * k + 0] = sums.w;
        out[4 * k + 1] = sums.u;
        out[4 * k + 2] = sums.v;
        out[4 * k + 3] = sums.p;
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
