// SPDX-License-Identifier: MIT
#include "pipeline/vector_env.hpp"

#include "common/error.hpp"
#include "formats/dataset.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <functional>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace davn::pipeline {

// One call's work: `count` items, item k done by fn(k); a failure is kept
// per item and rethrown, the first by item, once all are done.
struct VectorEnvironment::Job {
    std::size_t count = 0;
    std::function<void(std::size_t)> fn;
    std::vector<std::exception_ptr> errors;
    std::vector<std::size_t> env_of;  // the environment of each item, for the error's message
    std::size_t parts = 1;            // threads that share the items
    bool caller_works = false;        // the calling thread takes part 0
};

namespace {

void pause() noexcept {
#if defined(__x86_64__) || defined(__i386__)
    _mm_pause();
#endif
}

// How long a waiting thread spins before it sleeps: a batch's next call
// usually comes sooner (the caller's Python between two steps), and waking
// a sleeping thread takes far longer on a virtual machine.
constexpr auto spin_for = std::chrono::microseconds(2000);

// Spins until done() or spin_for has passed; true when done.
template <class Done> bool spin_until(Done done) {
    const auto until = std::chrono::steady_clock::now() + spin_for;
    for (;;) {
        for (int k = 0; k < 64; ++k) {
            if (done()) return true;
            pause();
        }
        // Another thread may need this core more (the one this waits for,
        // on a machine with other work).
        std::this_thread::yield();
        if (std::chrono::steady_clock::now() >= until) return false;
    }
}

void rethrow_first(std::vector<std::exception_ptr>& errors, const std::vector<std::size_t>& env_of) {
    for (std::size_t k = 0; k < errors.size(); ++k) {
        if (!errors[k]) continue;
        const auto e = std::exchange(errors[k], nullptr);
        try {
            std::rethrow_exception(e);
        } catch (const UsageError& u) {
            throw UsageError(fmt::format("environment {}: {}", env_of[k], u.what()));
        } catch (const Error& x) {
            throw Error(fmt::format("environment {}: {}", env_of[k], x.what()));
        }
    }
}

} // namespace

VectorEnvironment::VectorEnvironment(std::span<const Environment* const> prototypes, std::size_t envs,
                                     std::size_t threads, std::uint64_t first_seed) {
    if (prototypes.empty()) throw UsageError("a vector environment needs at least one trace");
    if (envs == 0) throw UsageError("a vector environment needs at least one environment (num_envs >= 1)");
    const Environment& first = *prototypes[0];
    for (const Environment* p : prototypes) {
        if (p->uavs() != first.uavs() || p->options().density_grid != first.options().density_grid) {
            throw UsageError(fmt::format(
                "the environments of a vector environment must have one shape: {} UAVs and a density grid of {} "
                "against {} UAVs and {}",
                p->uavs(), p->options().density_grid, first.uavs(), first.options().density_grid));
        }
    }
    m_envs.reserve(envs);
    for (std::size_t i = 0; i < envs; ++i) m_envs.push_back(*prototypes[i % prototypes.size()]);
    m_next_seed.resize(envs);
    for (std::size_t i = 0; i < envs; ++i) m_next_seed[i] = first_seed + i;
    m_pending.assign(envs, 0);

    auto& b = m_batch;
    b.envs = envs;
    b.uavs = first.uavs();
    b.features = formats::feature_count;
    b.grid = first.options().density_grid;
    b.observation.assign(envs * b.uavs * b.features, 0.0);
    b.collisions.assign(envs, 0);
    b.density.assign(envs * b.grid * b.grid, 0.0);
    b.reward.assign(envs, 0.0);
    b.terminated.assign(envs, 0);
    b.truncated.assign(envs, 0);
    b.step.assign(envs, 0);
    b.episode_step.assign(envs, 0);
    b.time_s.assign(envs, 0.0);
    b.vehicles.assign(envs, 0);
    b.uncovered.assign(envs, 0);
    b.details.assign(envs * b.uavs, UavDetail{});

    if (threads == 0) threads = std::max(1u, std::thread::hardware_concurrency());
    m_thread_count = threads = std::min(threads, envs);
    // The caller's thread works beside threads - 1 others in step() and
    // reset(); send()'s work runs on those others alone (at least one),
    // leaving the caller's thread to the learner. One thread needs no pool.
    if (threads > 1) {
        m_ranges = std::make_unique<Range[]>(threads);
        for (std::size_t w = 0; w + 1 < threads; ++w) m_threads.emplace_back([this, w] { work(w); });
    }
}

VectorEnvironment::~VectorEnvironment() {
    try {
        wait_sent();
    } catch (...) {  // an error of the last send, never received
    }
    m_stop.store(true, std::memory_order_release);
    m_generation.fetch_add(1, std::memory_order_acq_rel);
    m_generation.notify_all();
    for (auto& t : m_threads) t.join();
}

void VectorEnvironment::work(std::size_t worker) {
    std::uint64_t seen = 0;
    for (;;) {
        // Spin briefly (a batch's next call usually follows at once), then sleep.
        std::uint64_t g = seen;
        spin_until([&] { return (g = m_generation.load(std::memory_order_acquire)) != seen; });
        while (g == seen) {
            m_generation.wait(seen, std::memory_order_acquire);
            g = m_generation.load(std::memory_order_acquire);
        }
        seen = g;
        if (m_stop.load(std::memory_order_acquire)) return;
        Job& job = *m_job;
        run_items(job, worker + (job.caller_works ? 1 : 0));
        // The job is done when every worker has left it: none still holds it
        // when the next one starts.
        if (m_done.fetch_add(1, std::memory_order_acq_rel) + 1 == m_threads.size()) m_done.notify_all();
    }
}

namespace {

// Waits until every worker has left the job.
void wait_done(std::atomic<std::size_t>& done, std::size_t workers) {
    std::size_t d = 0;
    spin_until([&] { return (d = done.load(std::memory_order_acquire)) == workers; });
    while (d != workers) {
        done.wait(d, std::memory_order_acquire);
        d = done.load(std::memory_order_acquire);
    }
}

} // namespace

// Each thread takes the items of its own contiguous range from the front,
// so that it writes its own rows of the batch buffers (rows of several
// threads on one cache line would travel between the cores at every
// write); one that runs out takes from the back of another's range, since
// cores differ in speed (on virtual machines, by a fifth).
namespace {
std::uint64_t pack(std::uint32_t next, std::uint32_t end) { return (std::uint64_t{end} << 32) | next; }
std::uint32_t next_of(std::uint64_t r) { return static_cast<std::uint32_t>(r); }
std::uint32_t end_of(std::uint64_t r) { return static_cast<std::uint32_t>(r >> 32); }
} // namespace

void VectorEnvironment::run_item(Job& job, std::size_t k) {
    try {
        job.fn(k);
    } catch (...) {
        job.errors[k] = std::current_exception();
    }
}

void VectorEnvironment::run_items(Job& job, std::size_t part) {
    auto& mine = m_ranges[part].range;
    for (std::uint64_t r = mine.load(std::memory_order_acquire); next_of(r) < end_of(r);) {
        if (mine.compare_exchange_weak(r, pack(next_of(r) + 1, end_of(r)), std::memory_order_acq_rel))
            run_item(job, next_of(r));
    }
    for (std::size_t v = 1; v < job.parts; ++v) {
        auto& theirs = m_ranges[(part + v) % job.parts].range;
        for (std::uint64_t r = theirs.load(std::memory_order_acquire); next_of(r) < end_of(r);) {
            if (theirs.compare_exchange_weak(r, pack(next_of(r), end_of(r) - 1), std::memory_order_acq_rel))
                run_item(job, end_of(r) - 1);
        }
    }
}

void VectorEnvironment::start(Job& job, bool caller_works) {
    job.errors.assign(job.count, nullptr);
    if (m_threads.empty()) {
        for (std::size_t k = 0; k < job.count; ++k) run_item(job, k);
        return;
    }
    job.caller_works = caller_works;
    job.parts = m_threads.size() + (caller_works ? 1 : 0);
    for (std::size_t p = 0; p < job.parts; ++p) {
        const auto begin = static_cast<std::uint32_t>(job.count * p / job.parts),
                   end = static_cast<std::uint32_t>(job.count * (p + 1) / job.parts);
        m_ranges[p].range.store(pack(begin, end), std::memory_order_relaxed);
    }
    m_job = &job;
    m_done.store(0, std::memory_order_relaxed);
    m_generation.fetch_add(1, std::memory_order_acq_rel);
    m_generation.notify_all();
}

void VectorEnvironment::execute(Job& job) {
    start(job, true);
    if (m_threads.empty()) return;
    run_items(job, 0);  // beside the pool
    wait_done(m_done, m_threads.size());
}

void VectorEnvironment::record(std::size_t i) {
    const Environment& env = m_envs[i];
    auto& b = m_batch;
    const auto o = env.observation();
    std::copy(o.begin(), o.end(), b.observation.begin() + static_cast<std::ptrdiff_t>(i * b.uavs * b.features));
    b.collisions[i] = env.collisions();
    if (b.grid > 0) {
        const auto g = env.density();
        std::copy(g.begin(), g.end(), b.density.begin() + static_cast<std::ptrdiff_t>(i * b.grid * b.grid));
    }
    b.reward[i] = env.reward();
    b.terminated[i] = 0;  // episodes end by the time limit or the trace's end, never in a terminal state
    b.truncated[i] = env.truncated() ? 1 : 0;
    b.step[i] = env.step_index();
    b.episode_step[i] = env.episode_step();
    b.time_s[i] = env.time_s();
    b.vehicles[i] = env.vehicles();
    b.uncovered[i] = env.result().uncovered;
    uav_details(env, std::span<UavDetail>(b.details).subspan(i * b.uavs, b.uavs));
}

void VectorEnvironment::do_reset(std::size_t i, std::optional<std::uint64_t> seed, std::optional<std::uint64_t> start,
                                 std::span<const double> positions) {
    Environment& env = m_envs[i];
    // As davn.Env: every reset takes the next seed, whether it uses it or not.
    const std::uint64_t s = seed ? *seed : m_next_seed[i];
    m_next_seed[i] = Environment::next_episode_seed(s);
    env.reset(start ? *start : env.start_for_seed(s), positions);
    record(i);
    m_batch.reward[i] = 0.0;
}

void VectorEnvironment::do_step(std::size_t i, const double* action) {
    Environment& env = m_envs[i];
    // The episode ended at the last step (or none began): next-step autoreset.
    if (!env.started() || env.truncated()) {
        do_reset(i, std::nullopt, std::nullopt, {});
        return;
    }
    env.step(std::span<const double>(action, env.uavs() * 3));
    record(i);
}

void VectorEnvironment::reset(std::optional<std::uint64_t> base_seed, std::span<const std::uint8_t> mask,
                              std::span<const std::int64_t> starts, std::span<const double> positions) {
    const std::lock_guard lock(m_mutex);
    refuse_if_sent("reset");
    const std::size_t N = size(), U = m_batch.uavs;
    if (!mask.empty() && mask.size() != N)
        throw UsageError(fmt::format("reset mask: {} values given for {} environments", mask.size(), N));
    if (!starts.empty() && starts.size() != N)
        throw UsageError(fmt::format("reset starts: {} values given for {} environments", starts.size(), N));
    if (!positions.empty() && positions.size() != N * U * 3)
        throw UsageError(fmt::format("reset positions: {} values given, {} environments of {} UAVs need {}",
                                     positions.size(), N, U, N * U * 3));
    Job job;
    for (std::size_t i = 0; i < N; ++i)
        if (mask.empty() || mask[i]) job.env_of.push_back(i);
    job.count = job.env_of.size();
    job.fn = [&](std::size_t k) {
        const std::size_t i = job.env_of[k];
        std::optional<std::uint64_t> start;
        if (!starts.empty()) {
            if (starts[i] < 0) throw UsageError(fmt::format("start {} is not a step", starts[i]));
            start = static_cast<std::uint64_t>(starts[i]);
        }
        do_reset(i, base_seed ? std::optional<std::uint64_t>(*base_seed + i) : std::nullopt, start,
                 positions.empty() ? std::span<const double>{} : positions.subspan(i * U * 3, U * 3));
    };
    execute(job);
    rethrow_first(job.errors, job.env_of);
}

void VectorEnvironment::step(std::span<const double> actions) {
    const std::lock_guard lock(m_mutex);
    refuse_if_sent("step");
    const std::size_t N = size(), U = m_batch.uavs;
    if (actions.size() != N * U * 3)
        throw UsageError(fmt::format("actions: {} values given, {} environments of {} UAVs need {}", actions.size(), N,
                                     U, N * U * 3));
    Job job;
    job.count = N;
    job.env_of.resize(N);
    for (std::size_t i = 0; i < N; ++i) job.env_of[i] = i;
    job.fn = [&](std::size_t i) { do_step(i, actions.data() + i * U * 3); };
    execute(job);
    rethrow_first(job.errors, job.env_of);
}

void VectorEnvironment::send(std::span<const double> actions, std::span<const std::int64_t> ids) {
    const std::lock_guard lock(m_mutex);
    const std::size_t N = size(), U = m_batch.uavs;
    if (actions.size() != ids.size() * U * 3)
        throw UsageError(fmt::format("send: {} values of actions given, {} environments of {} UAVs need {}",
                                     actions.size(), ids.size(), U, ids.size() * U * 3));
    std::vector<std::uint8_t> here(N, 0);
    for (const auto id : ids) {
        if (id < 0 || static_cast<std::size_t>(id) >= N)
            throw UsageError(fmt::format("send: environment {} does not exist (0 to {})", id, N - 1));
        if (m_pending[static_cast<std::size_t>(id)] || here[static_cast<std::size_t>(id)])
            throw UsageError(fmt::format("send: environment {} was sent already; recv() it first", id));
        here[static_cast<std::size_t>(id)] = 1;
    }
    // The previous send's work finishes first: one job runs at a time.
    wait_sent();
    const std::size_t first = m_sent.size();
    for (std::size_t k = 0; k < ids.size(); ++k) {
        m_pending[static_cast<std::size_t>(ids[k])] = 1;
        m_sent.push_back(ids[k]);
    }
    m_sent_actions.assign(actions.begin(), actions.end());
    m_async = std::make_unique<Job>();
    Job& job = *m_async;
    job.count = ids.size();
    for (std::size_t k = 0; k < ids.size(); ++k) job.env_of.push_back(static_cast<std::size_t>(m_sent[first + k]));
    job.fn = [this, &job](std::size_t k) { do_step(job.env_of[k], m_sent_actions.data() + k * m_batch.uavs * 3); };
    start(job, false);
    if (m_threads.empty()) {
        m_async_errors.insert(m_async_errors.end(), job.errors.begin(), job.errors.end());
        m_async_env_of.insert(m_async_env_of.end(), job.env_of.begin(), job.env_of.end());
    } else {
        m_in_flight = true;
    }
}

// The sent environments' rows are recv()'s: another call would overwrite them.
void VectorEnvironment::refuse_if_sent(const char* what) const {
    if (!m_sent.empty())
        throw UsageError(fmt::format("{}: {} environments were sent and not received; recv() them first", what,
                                     m_sent.size()));
}

void VectorEnvironment::wait_sent() {
    if (m_in_flight) {
        wait_done(m_done, m_threads.size());
        m_in_flight = false;
        m_async_errors.insert(m_async_errors.end(), m_async->errors.begin(), m_async->errors.end());
        m_async_env_of.insert(m_async_env_of.end(), m_async->env_of.begin(), m_async->env_of.end());
    }
}

std::vector<std::int64_t> VectorEnvironment::recv() {
    const std::lock_guard lock(m_mutex);
    if (m_sent.empty()) throw UsageError("recv: nothing was sent");
    wait_sent();
    std::vector<std::int64_t> ids = std::move(m_sent);
    m_sent.clear();
    for (const auto id : ids) m_pending[static_cast<std::size_t>(id)] = 0;
    auto errors = std::move(m_async_errors);
    auto env_of = std::move(m_async_env_of);
    m_async_errors.clear();
    m_async_env_of.clear();
    rethrow_first(errors, env_of);
    return ids;
}

} // namespace davn::pipeline
