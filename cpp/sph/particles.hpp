// Particle storage (structure of arrays) and the raw-pointer view that the per-particle bodies
// take, so that the OpenMP loops and a CUDA kernel call the same HF_HD functions on the same
// layout (STYLE.md example 11). Positions are double, the rest float32 (DESIGN.md section 3).
#pragma once
#include <cstdint>
#include <vector>

#include "common.hpp"

namespace hf {

// The *_prev arrays hold the start of the step (symplectic) or step n-1 (Verlet).
struct Particles {
    std::vector<double> x, z, x_prev, z_prev;
    std::vector<float> vx, vz, rho, vx_prev, vz_prev, rho_prev;
    std::vector<float> ax, az, drho;   // last interaction pass (no gravity), until the next sort
    std::vector<float> bxx, bxz, bzz;  // kernel gradient correction matrix of the last pass
    std::vector<int32_t> id;           // stable particle number, for output in input order
    std::vector<uint8_t> type;         // ParticleType
    std::vector<int16_t> body;         // boundary motion body: 0 fixed, k > 0 moved by Python
    std::vector<int16_t> tag;          // structure number for force sums, -1 for none
    size_t size() const { return x.size(); }
};

struct ParticleView {
    double *x, *z, *x_prev, *z_prev;
    float *vx, *vz, *rho, *vx_prev, *vz_prev, *rho_prev;
    float *ax, *az, *drho;
    float *bxx, *bxz, *bzz;
    const uint8_t* type;
    const int16_t* body;
};

inline ParticleView view_of(Particles& s) {
    return {s.x.data(),  s.z.data(),  s.x_prev.data(),  s.z_prev.data(),  s.vx.data(),
            s.vz.data(), s.rho.data(), s.vx_prev.data(), s.vz_prev.data(), s.rho_prev.data(),
            s.ax.data(), s.az.data(), s.drho.data(),   s.bxx.data(),     s.bxz.data(),
            s.bzz.data(), s.type.data(), s.body.data()};
}

// Velocity of a moving boundary body over the current step [m/s].
struct BodyVelocity {
    float vx, vz;
};

}  // namespace hf
