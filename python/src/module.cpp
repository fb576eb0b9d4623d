// pybind11 bindings of the Python API's C++ core (python/mtc/ wraps them into Gymnasium and
// PettingZoo environments). Observation, reward and flag arrays are NumPy views of the
// core's buffers (their base object is the core, which they keep alive); steps and resets
// run with the GIL released.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <chrono>
#include <stdexcept>

#include "io/config.h"
#include "python/src/vec_core.h"
#include "scenarios/registry.h"

namespace py = pybind11;
using namespace pybind11::literals;
using mtc::python::VecCore;

namespace {

using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;

// The actions as num_envs x num_slots contiguous floats (converted only when the caller's
// array is not already float32 C-contiguous); any other size is a ValueError.
FloatArray checked_actions(const VecCore& c, const py::handle& actions) {
  FloatArray a = FloatArray::ensure(actions);
  if (!a) throw py::value_error("actions must be an array of numbers");
  const py::ssize_t want = static_cast<py::ssize_t>(c.num_envs()) * c.num_slots();
  if (a.size() != want) {
    throw py::value_error("actions must hold num_envs x slots = " + std::to_string(c.num_envs()) +
                          " x " + std::to_string(c.num_slots()) + " values, got " +
                          std::to_string(a.size()));
  }
  return a;
}

template <typename T>
py::array view(py::object self, T* data, std::vector<py::ssize_t> shape) {
  return py::array_t<T>(shape, data, self);
}

py::dict finished_dict(const mtc::env::FinishedEpisode& f, const std::string& metric) {
  const auto& m = f.metrics;
  py::dict stopped;
  for (const auto& [group, n] : m.stopped) stopped[py::str(group)] = n;
  py::dict metrics("mean_speed_mps"_a = m.mean_speed_mps, "speed_std_mps"_a = m.speed_std_mps,
                   "min_speed_mps"_a = m.min_speed_mps, "max_speed_mps"_a = m.max_speed_mps,
                   "outflow_vph"_a = m.outflow_vph, "speed_window_s"_a = m.speed_window_s,
                   "outflow_window_s"_a = m.outflow_window_s, "stopped"_a = stopped,
                   "collisions"_a = m.collisions, "inserted"_a = m.inserted,
                   "arrivals"_a = m.arrivals, "backlog"_a = m.backlog,
                   "in_network"_a = m.in_network, "wave_onset_s"_a = m.wave_onset_s);
  return py::dict("env"_a = f.env, "episode"_a = f.episode, "episode_return"_a = f.episode_return,
                  "length"_a = f.length, "terminated"_a = f.terminated,
                  "nonfinite_actions"_a = f.nonfinite_actions, "paper_metric"_a = metric,
                  "paper_metric_value"_a = m.paper_value(metric), "metrics"_a = metrics);
}

}  // namespace

PYBIND11_MODULE(_mtc, m) {
  m.doc() = "mtc's C++ core for the Python API (use the `mtc` package)";
  // Config errors carry file:line:col and a hint, as on the command line.
  py::register_exception<mtc::io::ConfigError>(m, "ConfigError", PyExc_ValueError);

  m.def("environments", [] {
    std::vector<std::string> names;
    for (const auto& spec : mtc::scenarios::environments()) names.emplace_back(spec.name);
    return names;
  });
  m.def(
      "config_yaml",
      [](const std::string& env, const std::string& obs, const std::string& path,
         const std::vector<std::string>& overrides) {
        return mtc::env::to_yaml(mtc::python::make_config(env, obs, path, overrides));
      },
      "env"_a, "obs"_a, "path"_a, "overrides"_a,
      "the resolved config as YAML (what `mtc train` saves)");

  py::class_<VecCore>(m, "VecCore")
      .def(py::init([](const std::string& env, const std::string& obs, const std::string& path,
                       const std::vector<std::string>& overrides, int32_t num_envs, int32_t threads,
                       uint64_t seed, bool next_step_autoreset) {
             return std::make_unique<VecCore>(mtc::python::make_config(env, obs, path, overrides),
                                              num_envs, threads, seed,
                                              next_step_autoreset ? mtc::env::Autoreset::kNextStep
                                                                  : mtc::env::Autoreset::kSameStep);
           }),
           "env"_a, "obs"_a, "path"_a, "overrides"_a, "num_envs"_a, "threads"_a, "seed"_a,
           "next_step_autoreset"_a = true)
      .def_property_readonly("num_envs", &VecCore::num_envs)
      .def_property_readonly("threads", &VecCore::threads)
      .def_property_readonly("num_slots", &VecCore::num_slots)
      .def_property_readonly("image", &VecCore::image)
      .def_property_readonly("image_channels", &VecCore::image_channels)
      .def_property_readonly("vector_dim", &VecCore::vector_dim)
      .def_property_readonly("paper_metric", &VecCore::paper_metric)
      .def_property_readonly("slot_vector_dim", &VecCore::slot_vector_dim)
      .def_property_readonly("env_name", [](const VecCore& c) { return c.config().env; })
      .def_property_readonly("observation", [](const VecCore& c) { return c.config().observation; })
      .def_property_readonly("dt_s", [](const VecCore& c) { return c.config().dt_s; })
      .def_property_readonly("horizon_steps",
                             [](const VecCore& c) { return c.config().horizon_steps; })
      .def_property_readonly("action_range",
                             [](const VecCore& c) {
                               return py::make_tuple(c.config().action_range[0],
                                                     c.config().action_range[1]);
                             })
      .def_property_readonly("action_kind", [](const VecCore& c) { return c.config().action_kind; })
      .def_property_readonly("camera_fixed",
                             [](const VecCore& c) { return c.config().camera_fixed; })
      .def_property_readonly("history_frames",
                             [](const VecCore& c) { return c.config().history_frames; })
      .def("config_yaml", [](const VecCore& c) { return mtc::env::to_yaml(c.config()); })
      // The views: one NumPy array per buffer; the same memory for the core's whole life.
      .def_property_readonly("observations",
                             [](py::object self) {
                               VecCore& c = self.cast<VecCore&>();
                               if (c.image()) {
                                 return view(self, c.images(),
                                             {c.num_envs(), c.image_channels(),
                                              mtc::env::kImageSize, mtc::env::kImageSize});
                               }
                               return view(self, c.vectors(), {c.num_envs(), c.vector_dim()});
                             })
      .def_property_readonly("rewards",
                             [](py::object self) {
                               VecCore& c = self.cast<VecCore&>();
                               return view(self, c.rewards(), {c.num_envs()});
                             })
      .def_property_readonly("terminated",
                             [](py::object self) {
                               VecCore& c = self.cast<VecCore&>();
                               return view(self, c.terminated(), {c.num_envs()});
                             })
      .def_property_readonly("truncated",
                             [](py::object self) {
                               VecCore& c = self.cast<VecCore&>();
                               return view(self, c.truncated(), {c.num_envs()});
                             })
      .def("precise_bounds",
           [](const VecCore& c) {
             if (c.image()) throw py::value_error("image observations have no precise bounds");
             py::array_t<float> lo(c.vector_dim()), hi(c.vector_dim());
             c.precise_bounds(lo.mutable_data(), hi.mutable_data());
             return py::make_tuple(lo, hi);
           })
      .def("reseed", &VecCore::reseed, "seed"_a, py::call_guard<py::gil_scoped_release>())
      .def("reset", &VecCore::reset, py::call_guard<py::gil_scoped_release>())
      .def("set_next_episode", &VecCore::set_next_episode, "episode"_a)
      .def(
          "step",
          [](VecCore& c, const py::handle& actions) {
            const FloatArray a = checked_actions(c, actions);
            const float* p = a.data();
            py::gil_scoped_release nogil;
            c.step(p);
          },
          "actions"_a)
      .def("take_finished",
           [](VecCore& c) {
             py::list out;
             for (const auto& f : c.take_finished()) out.append(finished_dict(f, c.paper_metric()));
             return out;
           })
      .def("slot_agents",
           [](const VecCore& c, int32_t i) {
             if (i < 0 || i >= c.num_envs()) throw py::index_error("env index out of range");
             return c.slot_agents(i);
           })
      .def("possible_agents", &VecCore::possible_agents)
      .def(
          "render",
          [](VecCore& c, int32_t i) {
            if (i < 0 || i >= c.num_envs()) throw py::index_error("env index out of range");
            int32_t h = 0, w = 0;
            const std::vector<uint8_t> gray = c.render(i, h, w);
            py::array_t<uint8_t> rgb({h, w, 3});
            uint8_t* out = rgb.mutable_data();
            for (size_t k = 0; k < gray.size(); ++k)
              out[3 * k] = out[3 * k + 1] = out[3 * k + 2] = gray[k];
            return rgb;
          },
          "env"_a = 0);

  // The benchmark's baseline: `steps` VecEnv steps in a C++ loop (no Python per step), on
  // the same core and actions the Python loop uses; returns seconds.
  m.def(
      "time_cpp_steps",
      [](VecCore& c, const py::handle& actions, int64_t steps) {
        const FloatArray a = checked_actions(c, actions);
        const float* p = a.data();
        py::gil_scoped_release nogil;
        const auto t0 = std::chrono::steady_clock::now();
        c.step_repeated(p, steps);
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      },
      "core"_a, "actions"_a, "steps"_a);
}
