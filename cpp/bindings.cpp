// Python bindings of the compiled core (the only file that knows about Python).
#include <nanobind/nanobind.h>
#include <nanobind/ndarray.h>
#include <nanobind/stl/string.h>
#include <nanobind/stl/vector.h>

#include <cstring>
#include <omp.h>
#include <vector>

#include "sph/engine.hpp"
#include "sph/interaction.hpp"
#include "sph/kernel.hpp"
#include "waves2dv/model.hpp"

namespace nb = nanobind;
using namespace nb::literals;

template <class T>
using Array1 = nb::ndarray<const T, nb::ndim<1>, nb::c_contig, nb::device::cpu>;

template <class T>
static std::vector<T> to_vector(const Array1<T>& a) {
    return std::vector<T>(a.data(), a.data() + a.shape(0));
}

template <class T>
static nb::ndarray<nb::numpy, T, nb::ndim<1>> to_numpy(const std::vector<T>& v) {
    T* data = new T[v.size()];
    std::memcpy(data, v.data(), v.size() * sizeof(T));
    nb::capsule owner(data, [](void* p) noexcept { delete[] static_cast<T*>(p); });
    return nb::ndarray<nb::numpy, T, nb::ndim<1>>(data, {v.size()}, owner);
}

static hf::Particles make_particles(nb::dict a) {
    hf::Particles s;
    s.x = to_vector(nb::cast<Array1<double>>(a["x"]));
    s.z = to_vector(nb::cast<Array1<double>>(a["z"]));
    s.vx = to_vector(nb::cast<Array1<float>>(a["vx"]));
    s.vz = to_vector(nb::cast<Array1<float>>(a["vz"]));
    s.rho = to_vector(nb::cast<Array1<float>>(a["rho"]));
    s.id = to_vector(nb::cast<Array1<int32_t>>(a["id"]));
    s.type = to_vector(nb::cast<Array1<uint8_t>>(a["type"]));
    s.body = to_vector(nb::cast<Array1<int16_t>>(a["body"]));
    s.tag = to_vector(nb::cast<Array1<int16_t>>(a["tag"]));
    if (a.contains("vx_prev")) {
        s.vx_prev = to_vector(nb::cast<Array1<float>>(a["vx_prev"]));
        s.vz_prev = to_vector(nb::cast<Array1<float>>(a["vz_prev"]));
        s.rho_prev = to_vector(nb::cast<Array1<float>>(a["rho_prev"]));
    }
    if (a.contains("bxx")) {
        s.bxx = to_vector(nb::cast<Array1<float>>(a["bxx"]));
        s.bxz = to_vector(nb::cast<Array1<float>>(a["bxz"]));
        s.bzz = to_vector(nb::cast<Array1<float>>(a["bzz"]));
    }
    return s;
}

static nb::dict particle_arrays(hf::Engine& e) {
    hf::Particles& s = e.particles();
    nb::dict d;
    d["x"] = to_numpy(s.x);
    d["z"] = to_numpy(s.z);
    d["vx"] = to_numpy(s.vx);
    d["vz"] = to_numpy(s.vz);
    d["rho"] = to_numpy(s.rho);
    d["vx_prev"] = to_numpy(s.vx_prev);
    d["vz_prev"] = to_numpy(s.vz_prev);
    d["rho_prev"] = to_numpy(s.rho_prev);
    d["bxx"] = to_numpy(s.bxx);
    d["bxz"] = to_numpy(s.bxz);
    d["bzz"] = to_numpy(s.bzz);
    d["ax"] = to_numpy(s.ax);
    d["az"] = to_numpy(s.az);
    d["drho"] = to_numpy(s.drho);
    d["id"] = to_numpy(s.id);
    d["type"] = to_numpy(s.type);
    d["body"] = to_numpy(s.body);
    d["tag"] = to_numpy(s.tag);
    return d;
}

NB_MODULE(_core, m) {
    m.doc() = "hybridflume compiled core: 2D weakly-compressible SPH engine";

    nb::class_<hf::Params>(m, "Params")
        .def(nb::init<>())
        .def_rw("h", &hf::Params::h)
        .def_rw("kernel_alpha", &hf::Params::kernel_alpha)
        .def_rw("mass_fluid", &hf::Params::mass_fluid)
        .def_rw("mass_bound", &hf::Params::mass_bound)
        .def_rw("rho0", &hf::Params::rho0)
        .def_rw("c0", &hf::Params::c0)
        .def_rw("gamma", &hf::Params::gamma)
        .def_rw("B", &hf::Params::B)
        .def_rw("gx", &hf::Params::gx)
        .def_rw("gz", &hf::Params::gz)
        .def_rw("viscosity", &hf::Params::viscosity)
        .def_rw("visco", &hf::Params::visco)
        .def_rw("visco_bound_factor", &hf::Params::visco_bound_factor)
        .def_rw("density_diffusion", &hf::Params::density_diffusion)
        .def_rw("delta", &hf::Params::delta)
        .def_rw("gradient_correction", &hf::Params::gradient_correction)
        .def_rw("integrator", &hf::Params::integrator)
        .def_rw("verlet_steps", &hf::Params::verlet_steps)
        .def_rw("cfl", &hf::Params::cfl)
        .def_rw("dtmin", &hf::Params::dtmin)
        .def_rw("xmin", &hf::Params::xmin)
        .def_rw("xmax", &hf::Params::xmax)
        .def_rw("zmin", &hf::Params::zmin)
        .def_rw("zmax", &hf::Params::zmax)
        .def_rw("rho_min", &hf::Params::rho_min)
        .def_rw("rho_max", &hf::Params::rho_max);

    nb::class_<hf::Engine>(m, "Engine")
        .def("__init__",
             [](hf::Engine* self, const hf::Params& p, nb::dict arrays, int nbodies, int ntags) {
                 new (self) hf::Engine(p, make_particles(arrays), nbodies, ntags);
             },
             "params"_a, "arrays"_a, "nbodies"_a, "ntags"_a)
        .def("step", &hf::Engine::step, nb::call_guard<nb::gil_scoped_release>(),
             "Advance one time step; returns dt.")
        .def("advance",
             [](hf::Engine& e, int nsteps) {
                 for (int i = 0; i < nsteps; ++i) e.step();
             },
             "nsteps"_a, nb::call_guard<nb::gil_scoped_release>(),
             "Advance nsteps steps without returning to Python between them; moving bodies keep "
             "the velocity last set (SPHModel.step drives them step by step).")
        .def("sort", &hf::Engine::sort)
        .def("evaluate", &hf::Engine::evaluate, nb::arg("gather") = false,
             nb::call_guard<nb::gil_scoped_release>(),
             "One interaction pass at the present state, no step: arrays() then holds its ax, "
             "az (without gravity) and drho. gather: by the GPU's form of the pass (each "
             "particle over all its neighbours) instead of the CPU's (each pair once).")
        .def("arrays", &particle_arrays,
             "Copies of all particle arrays (sorted by cell), with the last pass's ax, az, drho.")
        .def("pressure",
             [](hf::Engine& e) {
                 const auto& s = e.particles();
                 std::vector<float> p(s.size());
                 for (size_t i = 0; i < p.size(); ++i)
                     p[i] = hf::tait_pressure(s.rho[i], e.params());
                 return to_numpy(p);
             })
        .def("sample",
             [](hf::Engine& e, Array1<double> px, Array1<double> pz) {
                 if (px.shape(0) != pz.shape(0))
                     throw std::invalid_argument("sample: x and z must have the same length");
                 std::vector<float> out(4 * px.shape(0));
                 e.sample(px.data(), pz.data(), px.shape(0), out.data());
                 return to_numpy(out);
             },
             "x"_a, "z"_a)
        .def("set_body_velocity", &hf::Engine::set_body_velocity, "body"_a, "vx"_a, "vz"_a)
        .def("count_fluid_beyond", &hf::Engine::count_fluid_beyond, "x_section"_a, "z_min"_a,
             "Number of fluid particles with x > x_section and z > z_min.")
        .def("add_damping",
             [](hf::Engine& e, double x0, double x1, double beta, double zmin, double zmax) {
                 if (x1 == x0) throw std::invalid_argument("damping zone of zero length");
                 e.add_term({hf::ZONE_DAMPING, x0, x1, zmin, zmax, beta});
             },
             "x0"_a, "x1"_a, "beta"_a, "zmin"_a, "zmax"_a,
             "Append a damping zone to the step's zone terms: fluid velocities between x0 and "
             "x1 (and beyond x1) are damped every step, after the terms added before it.")
        .def("add_relaxation",
             [](hf::Engine& e, double x0, double dx, Array1<float> weight, Array1<float> bed,
                int nsig, double rate, bool vertical) {
                 return e.add_relaxation(x0, dx, to_vector(weight), to_vector(bed), nsig, rate,
                                         vertical);
             },
             "x0"_a, "dx"_a, "weight"_a, "bed"_a, "nsig"_a, "rate"_a, "vertical"_a,
             "Append a relaxation zone (source generation) to the step's zone terms: nodes x0 + "
             "i dx with weight C and bed level z_b, nsig sigma levels, coefdt rate (0: C per "
             "step). Returns its number; its target is set by set_relaxation_frames.")
        .def("set_relaxation_frames",
             [](hf::Engine& e, int zone, double t0, double t1, Array1<float> eta,
                Array1<float> u, Array1<float> w) {
                 e.set_relaxation_frames(zone, t0, t1, to_vector(eta), to_vector(u),
                                         to_vector(w));
             },
             "zone"_a, "t0"_a, "t1"_a, "eta"_a, "u"_a, "w"_a,
             "The relaxation zone's target at t0 and t1, flattened: eta [2, nx], u and w "
             "[2, nx, nsig]; between them it is linear in time.")
        .def("tag_forces",
             [](hf::Engine& e) {
                 std::vector<double> f;
                 for (const auto& t : e.tag_forces()) {
                     f.push_back(t[0]);
                     f.push_back(t[1]);
                 }
                 return to_numpy(f);
             })
        .def("removed",
             [](hf::Engine& e) {
                 nb::dict d;
                 d["out_of_domain"] = e.removed().out_of_domain;
                 d["non_finite"] = e.removed().non_finite;
                 d["density_out_of_range"] = e.removed().density_out_of_range;
                 return d;
             })
        .def("set_removed",
             [](hf::Engine& e, int64_t out, int64_t nonfinite, int64_t density) {
                 e.set_removed({out, nonfinite, density});
             })
        .def_rw("time", &hf::Engine::time)
        .def_rw("nstep", &hf::Engine::nstep)
        .def_rw("dt_clamped", &hf::Engine::dt_clamped)
        .def_rw("dt_next", &hf::Engine::dt_next)
        .def_prop_ro("size", [](hf::Engine& e) { return e.particles().size(); })
        .def_prop_ro("bytes_per_particle", &hf::Engine::bytes_per_particle);

    m.def("wendland", [](float q, float h) {
        return hf::wendland_w(q, hf::wendland_alpha(h));
    }, "q"_a, "h"_a, "Wendland C2 kernel value W(q) in 2D.");
    m.def("wendland_grad_factor", [](float q, float h) {
        return hf::wendland_grad_factor(q, hf::wendland_grad_coef(h));
    }, "q"_a, "h"_a, "F = (1/r) dW/dr of the 2D Wendland C2 kernel.");
    m.def("max_threads", []() { return omp_get_max_threads(); });
    m.def("set_threads", [](int n) {
        if (n < 1) throw std::invalid_argument("set_threads: the thread count must be >= 1");
        omp_set_num_threads(n);
    }, "n"_a, "Number of OpenMP threads of the core's parallel loops from now on.");

    nb::class_<hf::WaveModelParams>(m, "WaveModelParams")
        .def(nb::init<>())
        .def_rw("nx", &hf::WaveModelParams::nx)
        .def_rw("layers", &hf::WaveModelParams::layers)
        .def_rw("dx", &hf::WaveModelParams::dx)
        .def_rw("g", &hf::WaveModelParams::g)
        .def_rw("manning", &hf::WaveModelParams::manning)
        .def_rw("vertical_mixing", &hf::WaveModelParams::vertical_mixing)
        .def_rw("nonhydrostatic", &hf::WaveModelParams::nonhydrostatic)
        .def_rw("min_depth", &hf::WaveModelParams::min_depth)
        .def_rw("breaking", &hf::WaveModelParams::breaking)
        .def_rw("alpha", &hf::WaveModelParams::alpha)
        .def_rw("beta", &hf::WaveModelParams::beta);

    nb::class_<hf::WaveModel>(m, "WaveModel")
        .def("__init__",
             [](hf::WaveModel* self, const hf::WaveModelParams& p, Array1<double> depth) {
                 new (self) hf::WaveModel(p, to_vector(depth));
             },
             "params"_a, "depth"_a)
        .def("step", &hf::WaveModel::step, "dt"_a, "u_west"_a, "u_east"_a,
             nb::call_guard<nb::gil_scoped_release>())
        .def("set_sponge", &hf::WaveModel::set_sponge, "s_cell"_a, "s_face"_a)
        .def("set_incident", &hf::WaveModel::set_incident, "omega"_a, "phase"_a, "eta_amp"_a,
             "u_amp"_a, "u_interface_amp"_a, "ramp_time"_a, "c"_a)
        .def("advance_to", &hf::WaveModel::advance_to, "t_end"_a, "cfl"_a, "dt_max"_a,
             nb::call_guard<nb::gil_scoped_release>())
        .def_ro("last_dt", &hf::WaveModel::last_dt)
        .def_rw("time", &hf::WaveModel::time)
        .def_prop_rw("zeta", [](hf::WaveModel& m) { return to_numpy(m.zeta); },
                     [](hf::WaveModel& m, Array1<double> v) { m.zeta = to_vector(v); },
                     nb::for_getter(nb::rv_policy::automatic))
        .def_prop_rw("u", [](hf::WaveModel& m) { return to_numpy(m.u); },
                     [](hf::WaveModel& m, Array1<double> v) { m.u = to_vector(v); },
                     nb::for_getter(nb::rv_policy::automatic))
        .def_prop_rw("w", [](hf::WaveModel& m) { return to_numpy(m.w); },
                     [](hf::WaveModel& m, Array1<double> v) { m.w = to_vector(v); },
                     nb::for_getter(nb::rv_policy::automatic))
        .def_prop_rw("breaking", [](hf::WaveModel& m) { return to_numpy(m.breaking); },
                     [](hf::WaveModel& m, Array1<uint8_t> v) { m.breaking = to_vector(v); },
                     nb::for_getter(nb::rv_policy::automatic))
        .def_prop_ro("q", [](hf::WaveModel& m) { return to_numpy(m.q); },
                     nb::rv_policy::automatic)
        .def_prop_ro("depth", [](hf::WaveModel& m) { return to_numpy(m.depth); },
                     nb::rv_policy::automatic);
}
