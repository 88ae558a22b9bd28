// Shared definitions of the SPH core.
//
// HF_HD marks functions that are plain arithmetic on scalars, so that a CUDA backend can compile
// the same pair physics as __host__ __device__ (DESIGN.md section 1). On the CPU it is empty.
#pragma once

#if defined(__CUDACC__)
#define HF_HD __host__ __device__ inline
#else
#define HF_HD inline
#endif

#include <cstdint>

namespace hf {

// Particle kinds: fluid particles move with the flow, boundary particles (DBC) do not.
enum ParticleType : uint8_t { FLUID = 0, BOUNDARY = 1 };

// Density diffusion term in the continuity equation.
enum DensityDiffusion : int { DDT_NONE = 0, DDT_MOLTENI = 1, DDT_FOURTAKAS = 2 };

// Viscosity model in the momentum equation.
enum Viscosity : int { VISCO_ARTIFICIAL = 0, VISCO_LAMINAR = 1 };

enum Integrator : int { SYMPLECTIC = 0, VERLET = 1 };

// Pressure gradient in the momentum equation: the standard symmetric SPH form, or that form with
// the kernel gradient corrected (validation/standing_wave).
enum GradientCorrection : int { GRADIENT_STANDARD = 0, GRADIENT_KGC = 1 };

// Physical and numerical constants of one simulation; set once from the resolved set-up by
// Python (sph.model.make_params), which holds every default.
struct Params {
    float h;              // smoothing length [m], h = coefh * sqrt(2) * dp in 2D
    float kernel_alpha;   // Wendland C2 normalisation 7 / (4 pi h^2) [1/m^2]
    float mass_fluid;     // rho0 * dp^2 [kg/m]
    float mass_bound;     // rho0 * dp^2 [kg/m]
    float rho0;           // reference density [kg/m^3]
    float c0;             // numerical speed of sound [m/s]
    float gamma;          // Tait exponent
    float B;              // Tait stiffness c0^2 rho0 / gamma [Pa]
    float gx, gz;         // gravity [m/s^2]
    int viscosity;        // Viscosity enum
    float visco;          // artificial viscosity alpha (Monaghan 1992) or kinematic viscosity nu [m^2/s]
    float visco_bound_factor;  // viscosity multiplier between fluid and boundary (ViscoBoundFactor)
    int density_diffusion;// DensityDiffusion enum
    float delta;          // density diffusion coefficient (0.1)
    int gradient_correction;  // GradientCorrection enum
    int integrator;       // Integrator enum
    int verlet_steps;     // Verlet: a first-order (Euler) step every this many steps (40)
    float cfl;            // Courant number (cflnumber)
    double dtmin;         // floor of the variable time step [s]
    double xmin, xmax, zmin, zmax;  // domain box: fluid outside it is removed
    float rho_min, rho_max;        // admissible density: fluid outside is removed
};

}  // namespace hf
