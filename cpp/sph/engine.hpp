// The SPH engine: particle storage, neighbour sort, the interaction pass and the integrators.
// It knows arrays and numbers, not case files (DESIGN.md section 1); Python builds the particles,
// sets body motions and reads results.
//
// A step: the integrator (its passes and per-particle updates), then the zone terms in the order
// they were added, then the force sums of tagged structures. Every per-particle loop calls an
// HF_HD body over raw views (integrate.hpp, step_terms.hpp, passes.hpp).
#pragma once
#include <array>
#include <cstdint>
#include <vector>
#include "common.hpp"
#include "integrate.hpp"
#include "interaction.hpp"
#include "neighbours.hpp"
#include "particles.hpp"
#include "step_terms.hpp"

namespace hf {

// Why particles were removed, counted over the run.
struct RemovalCounts {
    int64_t out_of_domain = 0;
    int64_t non_finite = 0;
    int64_t density_out_of_range = 0;
};

class Engine {
public:
    Engine(const Params& params, Particles particles, int nbodies, int ntags);

    // One time step of length dt_next with the configured integrator; returns the dt taken.
    double step();
    // Sort by cell and drop invalid particles; done by step() itself, and before any sampling.
    void sort();
    // One interaction pass at the present state (ax, az, drho, correction) and the force
    // sums of tagged structures, no step: to inspect the right-hand side, or to have the
    // forces of the initial state before the first step. gather: by the GPU's form of the pass
    // (each particle over all its neighbours) instead of the CPU's (each pair once).
    void evaluate(bool gather = false) {
        sort();
        interact(gather);
        accumulate_tag_forces();
    }

    // Kernel sums at points over fluid particles: per point
    // [sum V_b W, sum V_b W vx_b, sum V_b W vz_b, sum V_b W (P_b + rho_b g.(x - x_b))] with
    // V_b = m_b / rho_b (the pressure term with the hydrostatic difference to the point).
    void sample(const double* px, const double* pz, size_t npoints, float* out);

    // Fluid particles with x > x_section and z > z_min (overtopping volume behind a section).
    int64_t count_fluid_beyond(double x_section, double z_min) const;

    void set_body_velocity(int body, float vx, float vz);
    // Appends a zone term; terms act in the order they were added.
    void add_term(const ZoneTerm& term) { terms_.push_back(term); }
    // Appends a relaxation zone (step_terms.hpp) on nx = weight.size() nodes from x0, dx apart,
    // nsig sigma levels; returns its number for set_relaxation_frames.
    int add_relaxation(double x0, double dx, std::vector<float> weight, std::vector<float> bed,
                       int nsig, double rate, bool vertical);
    // The zone's target at t0 and t1: eta [2][nx], u and w [2][nx][nsig].
    void set_relaxation_frames(int zone, double t0, double t1, std::vector<float> eta,
                               std::vector<float> u, std::vector<float> w);
    // Restores the counters of a resumed run.
    void set_removed(const RemovalCounts& r) { removed_ = r; }

    const Params& params() const { return p_; }
    Particles& particles() { return s_; }
    const RemovalCounts& removed() const { return removed_; }
    const std::vector<std::array<double, 2>>& tag_forces() const { return tag_force_; }
    double time = 0.0;
    int64_t nstep = 0;
    int64_t dt_clamped = 0;   // passes where the variable dt fell below dtmin
    double dt_next = 0.0;     // dt of the next step, from the limits of the last passes
    size_t bytes_per_particle() const;

private:
    struct PassMax { double force = 0.0, visc = 0.0; };
    PassMax interact(bool gather = false);
    double next_dt(const PassMax& m);
    StepConstants step_constants() const;
    void step_symplectic();
    void step_verlet();
    void accumulate_tag_forces();
    void run_zone_terms(double dt, double time_end);
    template <class T> void permute(std::vector<T>& v, size_t n);

    Params p_;
    Particles s_;
    CellGrid grid_;
    std::vector<BodyVelocity> body_vel_;
    std::vector<std::array<double, 2>> tag_force_;
    std::vector<ZoneTerm> terms_;
    // Storage of the relaxation zones' targets, which their terms view.
    struct RelaxationStore {
        size_t term;
        std::vector<float> weight, bed, eta, u, w;
    };
    std::vector<RelaxationStore> relax_;
    RemovalCounts removed_;
    // Work arrays of the sort and the interaction pass.
    std::vector<uint32_t> cell_, order_, count_;
    std::vector<unsigned char> scratch_;
    std::vector<NeighbourState> nstate_;
    std::vector<float> xf_, zf_;
    double last_dt_ = 0.0;
};

}  // namespace hf
