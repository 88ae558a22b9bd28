// CUDA kernels of the SPH step: each is one line around the same per-particle HF_HD body that
// the OpenMP loops of engine.cpp call (integrate.hpp, step_terms.hpp, passes.hpp), over the same
// raw views. Not linked into the Python extension yet (no CUDA backend runs them); .ci/run
// compiles this file with nvcc so that every body stays compilable for the device.
#include "integrate.hpp"
#include "passes.hpp"
#include "step_terms.hpp"

namespace hf {

__device__ inline long particle_index() { return blockIdx.x * (long)blockDim.x + threadIdx.x; }

__global__ void pack_neighbour_state_kernel(ParticleView v, long n, Params p,
                                            NeighbourState* out) {
    const long i = particle_index();
    if (i < n) out[i] = pack_neighbour_state(v, i, p);
}

__global__ void interact_kernel(InteractionView in, CellView g, PairConstants c, ParticleView out,
                                long n, PassLimits* limits) {
    const long a = particle_index();
    if (a < n) limits[a] = interact_particle(a, in, g, c, out);
}

__global__ void symplectic_predict_kernel(ParticleView v, long n, float hdt, StepConstants c) {
    const long i = particle_index();
    if (i < n) symplectic_predict(v, i, hdt, c);
}

__global__ void symplectic_correct_kernel(ParticleView v, long n, double dt, StepConstants c) {
    const long i = particle_index();
    if (i < n) symplectic_correct(v, i, dt, c);
}

__global__ void verlet_kernel(ParticleView v, long n, double dt, bool euler, StepConstants c) {
    const long i = particle_index();
    if (i < n) verlet_update(v, i, dt, euler, c);
}

__global__ void zone_terms_kernel(ParticleView v, long n, const ZoneTerm* terms, int nterms,
                                  double dt, bool both_chains) {
    const long i = particle_index();
    if (i < n) apply_zone_terms(v, i, terms, nterms, dt, both_chains);
}

__global__ void sample_kernel(const double* px, const double* pz, long npoints, ParticleView v,
                              CellView g, Params p, PointSums* out) {
    const long k = particle_index();
    if (k < npoints) out[k] = sample_point(px[k], pz[k], v, g, p);
}

}  // namespace hf
