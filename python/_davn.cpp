// SPDX-License-Identifier: MIT
// The native part of the Python package: pipeline::Environment for
// davn.Env (python/davn/env.py), which adds the Gym-style API around it,
// and pipeline::VectorEnvironment for davn.VectorEnv (python/davn/vector.py).
// Env's observations and info are fresh numpy arrays each call (a caller
// may keep them); VectorEnv's are views of its batch buffers. Steps run
// without the GIL.

#include "common/error.hpp"
#include "common/road.hpp"
#include "formats/dataset.hpp"
#include "pipeline/benchmark.hpp"
#include "pipeline/config.hpp"
#include "pipeline/env.hpp"
#include "pipeline/score.hpp"
#include "pipeline/score_fields.hpp"
#include "pipeline/vector_env.hpp"

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace py = pybind11;
using davn::pipeline::Environment;

namespace {

using davn::pipeline::UavDetail;

class Core {
public:
    Core(const std::string& trace, const std::optional<std::string>& config, const std::vector<std::string>& overrides,
         std::uint64_t episode_steps, double coverage_weight, double energy_weight, std::size_t density_grid,
         const std::optional<std::array<double, 4>>& density_area)
        : m_env(trace, make_config(config, overrides),
                davn::pipeline::EnvOptions{episode_steps, {coverage_weight, energy_weight}, density_grid,
                                           area(density_area)}) {}

    const Environment& env() const { return m_env; }

    // The GIL is released while the kernel runs, so that environments in
    // other threads step meanwhile; the lock keeps one environment's calls
    // apart if two threads share it.
    py::tuple reset(std::uint64_t start, const std::optional<py::array_t<double, py::array::c_style | py::array::forcecast>>& positions) {
        std::span<const double> p;
        if (positions) p = std::span<const double>(positions->data(), static_cast<std::size_t>(positions->size()));
        py::gil_scoped_release unlocked;
        std::lock_guard lock(m_mutex);
        m_env.reset(start, p);
        py::gil_scoped_acquire locked;
        return py::make_tuple(observation(), info());
    }

    py::tuple step(const py::array_t<double, py::array::c_style | py::array::forcecast>& action) {
        const std::span<const double> a(action.data(), static_cast<std::size_t>(action.size()));
        py::gil_scoped_release unlocked;
        std::lock_guard lock(m_mutex);
        m_env.step(a);
        py::gil_scoped_acquire locked;
        // Episodes end by the time limit or the trace's end, never in a terminal state.
        return py::make_tuple(observation(), m_env.reward(), false, m_env.truncated(), info());
    }

    // (n, 2): x and y of the vehicles on the road at this step.
    py::array_t<double> vehicle_positions() const {
        // The lock before the GIL, as in step(): the other order could deadlock with it.
        py::gil_scoped_release unlocked;
        std::lock_guard lock(m_mutex);
        py::gil_scoped_acquire locked;
        if (!m_env.started()) throw davn::UsageError("call reset() before vehicle_positions()");
        const auto x = m_env.vehicle_x(), y = m_env.vehicle_y();
        py::array_t<double> xy({static_cast<py::ssize_t>(x.size()), py::ssize_t{2}});
        auto* d = xy.mutable_data();
        for (std::size_t j = 0; j < x.size(); ++j) {
            d[2 * j] = x[j];
            d[2 * j + 1] = y[j];
        }
        return xy;
    }

private:
    // (x_min, y_min, x_max, y_max), as /road/area stores it.
    static std::optional<davn::Area> area(const std::optional<std::array<double, 4>>& a) {
        if (!a) return std::nullopt;
        return davn::Area{(*a)[0], (*a)[1], (*a)[2], (*a)[3]};
    }

    static davn::pipeline::Config make_config(const std::optional<std::string>& path,
                                              const std::vector<std::string>& overrides) {
        auto c = path ? davn::pipeline::load_config(*path) : davn::pipeline::Config{};
        for (const auto& o : overrides) davn::pipeline::apply_override(c, o);
        return c;  // the environment validates it over the trace's scenario (D31)
    }

    py::dict observation() const {
        const auto U = static_cast<py::ssize_t>(m_env.uavs());
        const auto F = static_cast<py::ssize_t>(davn::formats::feature_count);
        py::array_t<double> uav({U, F});
        const auto o = m_env.observation();
        std::copy(o.begin(), o.end(), uav.mutable_data());
        py::dict d;
        d["uav"] = std::move(uav);
        // A 0-d int32 array, as its space (not a Python int).
        py::array_t<std::int32_t> collisions(std::vector<py::ssize_t>{});
        *collisions.mutable_data() = m_env.collisions();
        d["collisions"] = std::move(collisions);
        if (const auto G = static_cast<py::ssize_t>(m_env.options().density_grid); G > 0) {
            py::array_t<double> grid({G, G});
            const auto g = m_env.density();
            std::copy(g.begin(), g.end(), grid.mutable_data());
            d["density"] = std::move(grid);
        }
        return d;
    }

    // The step, and its details per UAV as one record array whose fields are
    // named as the dataset's /details (one allocation, not one per field).
    py::dict info() const {
        const auto& r = m_env.result();
        const auto U = m_env.uavs();
        py::array_t<UavDetail> uav(static_cast<py::ssize_t>(U));
        davn::pipeline::uav_details(m_env, std::span<UavDetail>(uav.mutable_data(), U));
        py::dict out;
        out["step"] = m_env.step_index();
        out["episode_step"] = m_env.episode_step();
        out["time"] = m_env.time_s();
        out["vehicles"] = m_env.vehicles();
        out["uncovered_vehicles"] = r.uncovered;
        out["uav"] = std::move(uav);
        return out;
    }

    Environment m_env;
    mutable std::mutex m_mutex;
};

// N environments over copies of Cores' environments, and their batch
// buffers as numpy views that keep this object alive.
class VectorCore {
public:
    using Doubles = py::array_t<double, py::array::c_style | py::array::forcecast>;
    using Ids = py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>;

    VectorCore(const std::vector<const Core*>& prototypes, std::size_t envs, std::size_t threads,
               std::uint64_t first_seed)
        : m_vec(envs_of(prototypes), envs, threads, first_seed) {}

    const davn::pipeline::VectorEnvironment& vec() const { return m_vec; }

    void reset(std::optional<std::uint64_t> seed, const std::optional<py::array_t<std::uint8_t, py::array::c_style | py::array::forcecast>>& mask,
               const std::optional<Ids>& starts, const std::optional<Doubles>& positions) {
        std::span<const std::uint8_t> m;
        std::span<const std::int64_t> s;
        std::span<const double> p;
        if (mask) m = {mask->data(), static_cast<std::size_t>(mask->size())};
        if (starts) s = {starts->data(), static_cast<std::size_t>(starts->size())};
        if (positions) p = {positions->data(), static_cast<std::size_t>(positions->size())};
        py::gil_scoped_release unlocked;
        m_vec.reset(seed, m, s, p);
    }

    void step(const Doubles& actions) {
        const std::span<const double> a(actions.data(), static_cast<std::size_t>(actions.size()));
        py::gil_scoped_release unlocked;
        m_vec.step(a);
    }

    void send(const Doubles& actions, const Ids& ids) {
        const std::span<const double> a(actions.data(), static_cast<std::size_t>(actions.size()));
        const std::span<const std::int64_t> i(ids.data(), static_cast<std::size_t>(ids.size()));
        py::gil_scoped_release unlocked;
        m_vec.send(a, i);
    }

    py::array_t<std::int64_t> recv() {
        std::vector<std::int64_t> ids;
        {
            py::gil_scoped_release unlocked;
            ids = m_vec.recv();
        }
        return py::array_t<std::int64_t>(static_cast<py::ssize_t>(ids.size()), ids.data());
    }

    // What reset() or step() returns, (obs, reward, terminated, truncated,
    // info), for environments `ids` (all when none): copies of their rows of
    // the batch buffers, or, with copy false and all, views of the buffers
    // (self their base). Built here: one call instead of one per array.
    static py::tuple results(const py::object& self, bool copy, const std::optional<Ids>& ids) {
        const auto& b = self.cast<const VectorCore&>().m_vec.batch();
        const auto U = static_cast<py::ssize_t>(b.uavs), F = static_cast<py::ssize_t>(b.features),
                   G = static_cast<py::ssize_t>(b.grid);
        const auto n = ids ? static_cast<py::ssize_t>(ids->size()) : static_cast<py::ssize_t>(b.envs);
        const std::int64_t* rows = ids ? ids->data() : nullptr;
        for (py::ssize_t k = 0; rows != nullptr && k < n; ++k)
            if (rows[k] < 0 || static_cast<std::size_t>(rows[k]) >= b.envs)
                throw davn::UsageError(fmt::format("environment {} does not exist (0 to {})", rows[k], b.envs - 1));
        auto field = [&](const auto* data, py::dtype dtype, std::vector<py::ssize_t> shape) -> py::array {
            using T = std::remove_cv_t<std::remove_pointer_t<decltype(data)>>;
            std::size_t per_row = 1;
            for (const auto d : shape) per_row *= static_cast<std::size_t>(d);
            shape.insert(shape.begin(), n);
            if (!copy && rows == nullptr) return py::array(dtype, shape, data, self);
            py::array out(dtype, shape);
            auto* to = static_cast<T*>(out.mutable_data());
            if (rows == nullptr) {
                std::copy(data, data + static_cast<std::size_t>(n) * per_row, to);
            } else {
                for (py::ssize_t k = 0; k < n; ++k) {
                    const auto* from = data + static_cast<std::size_t>(rows[k]) * per_row;
                    std::copy(from, from + per_row, to + static_cast<std::size_t>(k) * per_row);
                }
            }
            return out;
        };
        const auto boolean = py::dtype("?");  // the buffers' bytes are 0 or 1
        py::dict obs;
        obs["uav"] = field(b.observation.data(), py::dtype::of<double>(), {U, F});
        obs["collisions"] = field(b.collisions.data(), py::dtype::of<std::int32_t>(), {});
        if (G > 0) obs["density"] = field(b.density.data(), py::dtype::of<double>(), {G, G});
        py::dict info;
        info["step"] = field(b.step.data(), py::dtype::of<std::uint64_t>(), {});
        info["episode_step"] = field(b.episode_step.data(), py::dtype::of<std::uint64_t>(), {});
        info["time"] = field(b.time_s.data(), py::dtype::of<double>(), {});
        info["vehicles"] = field(b.vehicles.data(), py::dtype::of<std::uint32_t>(), {});
        info["uncovered_vehicles"] = field(b.uncovered.data(), py::dtype::of<std::uint32_t>(), {});
        info["uav"] = field(b.details.data(), py::dtype::of<UavDetail>(), {U});
        // Gymnasium's vector info: which environments have each key (all).
        for (const char* key : {"step", "episode_step", "time", "vehicles", "uncovered_vehicles", "uav"}) {
            py::array every(boolean, std::vector<py::ssize_t>{n});
            std::fill_n(static_cast<std::uint8_t*>(every.mutable_data()), n, std::uint8_t{1});
            info[(std::string("_") + key).c_str()] = std::move(every);
        }
        return py::make_tuple(std::move(obs), field(b.reward.data(), py::dtype::of<double>(), {}),
                              field(b.terminated.data(), boolean, {}), field(b.truncated.data(), boolean, {}),
                              std::move(info));
    }

private:
    static std::vector<const Environment*> envs_of(const std::vector<const Core*>& cores) {
        std::vector<const Environment*> out;
        for (const Core* c : cores) out.push_back(&c->env());
        return out;
    }

    davn::pipeline::VectorEnvironment m_vec;
};

} // namespace

PYBIND11_MODULE(_davn, m) {
    m.doc() = "davn's native environment core; use davn.Env";
    PYBIND11_NUMPY_DTYPE(davn::pipeline::UavDetail, clipped, vehicles_in_range, energy_d2v_mean, energy_d2v_sum, energy_d2d,
                         energy_move, delay_safety_mean, delay_state_mean, deadline_miss_share,
                         queue_sojourn_safety, queue_sojourn_state, queue_load, queue_unstable);
    py::register_exception_translator([](std::exception_ptr e) {
        try {
            if (e) std::rethrow_exception(e);
        } catch (const davn::UsageError& u) {
            PyErr_SetString(PyExc_ValueError, u.what());
        } catch (const davn::Error& x) {
            PyErr_SetString(PyExc_RuntimeError, x.what());
        }
    });
    m.attr("feature_names") = std::vector<std::string>(davn::formats::feature_names().begin(),
                                                       davn::formats::feature_names().end());
    py::class_<Core>(m, "Core")
        .def(py::init<const std::string&, const std::optional<std::string>&, const std::vector<std::string>&,
                      std::uint64_t, double, double, std::size_t, const std::optional<std::array<double, 4>>&>(),
             py::arg("trace"), py::arg("config"), py::arg("overrides"), py::arg("episode_steps"),
             py::arg("coverage_weight"), py::arg("energy_weight"), py::arg("density_grid"),
             py::arg("density_area"))
        .def("reset", &Core::reset, py::arg("start"), py::arg("positions") = py::none())
        .def("step", &Core::step, py::arg("action"))
        .def("vehicle_positions", &Core::vehicle_positions)
        .def("start_for_seed", [](const Core& c, std::uint64_t seed) { return c.env().start_for_seed(seed); })
        .def_static("next_episode_seed", &Environment::next_episode_seed, py::arg("seed"))
        .def_property_readonly("uavs", [](const Core& c) { return c.env().uavs(); })
        .def_property_readonly("trace_steps", [](const Core& c) { return c.env().trace_steps(); })
        .def_property_readonly("step_s", [](const Core& c) { return c.env().step_s(); })
        .def_property_readonly("max_horizontal_mps",
                               [](const Core& c) {
                                   std::vector<double> v;
                                   for (std::size_t i = 0; i < c.env().uavs(); ++i) v.push_back(c.env().max_horizontal_mps(i));
                                   return v;
                               })
        .def_property_readonly("max_vertical_mps", [](const Core& c) { return c.env().max_vertical_mps(); })
        .def_property_readonly("z_range_m",
                               [](const Core& c) {
                                   const auto& t = c.env().config().params.trajectory;
                                   return std::make_pair(t.z_min_m, t.z_max_m);
                               })
        .def_property_readonly("density_area",
                               [](const Core& c) {
                                   const auto& a = c.env().density_area();
                                   return py::make_tuple(a.x_min_m, a.y_min_m, a.x_max_m, a.y_max_m);
                               })
        .def_property_readonly("dataset_seed", [](const Core& c) { return c.env().config().seed; })
        .def_property_readonly("reference_energy_j", [](const Core& c) { return c.env().reference_energy_j(); })
        .def_property_readonly("config_text",
                               [](const Core& c) { return davn::pipeline::normalised_text(c.env().config()); })
        // The score of the episode so far, as davn score's JSON row.
        .def("episode_score", [](const Core& c) { return davn::pipeline::score_row(c.env().episode_score()).dump(); });

    py::class_<VectorCore>(m, "VectorCore")
        .def(py::init<const std::vector<const Core*>&, std::size_t, std::size_t, std::uint64_t>(), py::arg("prototypes"),
             py::arg("num_envs"), py::arg("num_threads"), py::arg("first_seed"))
        .def("reset", &VectorCore::reset, py::arg("seed") = py::none(), py::arg("mask") = py::none(),
             py::arg("starts") = py::none(), py::arg("positions") = py::none())
        .def("step", &VectorCore::step, py::arg("actions"))
        .def("send", &VectorCore::send, py::arg("actions"), py::arg("env_ids"))
        .def("recv", &VectorCore::recv)
        .def("results", &VectorCore::results, py::arg("copy"), py::arg("env_ids") = py::none())
        .def_property_readonly("num_envs", [](const VectorCore& v) { return v.vec().size(); })
        .def_property_readonly("num_threads", [](const VectorCore& v) { return v.vec().threads(); });

    py::list metrics;
    for (const auto& metric : davn::pipeline::metrics()) {
        metrics.append(py::make_tuple(std::string(metric.key), std::string(metric.unit), std::string(metric.description)));
    }
    m.attr("metrics") = metrics;  // (key, unit, description) of davn score's metrics
    py::list fields;
    for (const auto& f : davn::pipeline::score_fields()) {
        fields.append(py::make_tuple(std::string(f.key), std::string(f.unit), std::string(f.meaning)));
    }
    m.attr("score_fields") = fields;  // (key, unit, meaning) of every key of a score row
    m.def(
        "score",
        [](const std::vector<std::string>& inputs, const std::string& split, double coverage_weight,
           double energy_weight) {
            const auto scores = davn::pipeline::score_inputs(inputs, split, {coverage_weight, energy_weight});
            auto rows = nlohmann::json::array();
            for (const auto& s : scores) rows.push_back(davn::pipeline::score_row(s));
            return rows.dump();
        },
        py::arg("inputs"), py::arg("split"), py::arg("coverage_weight"), py::arg("energy_weight"),
        "davn score's rows (JSON) of datasets and sweep folders");
    m.def(
        "benchmark_row",
        [](const std::string& dir, const std::string& name, const std::vector<std::string>& scores) {
            const auto task = davn::pipeline::read_task_record(dir);
            std::vector<davn::pipeline::Score> parsed;
            for (const auto& s : scores)
                parsed.push_back(davn::pipeline::score_from_row(nlohmann::json::parse(s), dir));
            return davn::pipeline::leader_row_json(davn::pipeline::leader_row(task, name, false, parsed)).dump();
        },
        py::arg("dir"), py::arg("name"), py::arg("scores"),
        "a leaderboard row (JSON) of one score per test trace of the task in DIR");
}
