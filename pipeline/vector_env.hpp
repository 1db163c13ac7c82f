// SPDX-License-Identifier: MIT
#pragma once

// N environments stepped together on a pool of threads (davn.VectorEnv,
// docs/ENV.md), writing into batch buffers that a caller (the Python
// module) exposes without copying.
//
// Each environment is a copy of a prototype Environment (copies share the
// trace's side) with its own episode and seed sequence, exactly as a lone
// environment: reset with seed s gives environment i the seed s + i, and
// its k-th reset after that s + i + k. An environment's results depend on
// its own seeds and actions alone, never on the threads, so any thread
// count gives the same bytes.
//
// Autoreset is next-step (Gymnasium 1.x): the step after an environment's
// episode ended resets it instead (its action is ignored; reward 0, not
// truncated), and returns the new episode's first observation.

#include "pipeline/env.hpp"

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <mutex>
#include <optional>
#include <span>
#include <thread>
#include <vector>

namespace davn::pipeline {

// What a batch of environments gave, one row per environment.
struct Batch {
    std::size_t envs = 0, uavs = 0, features = 0, grid = 0;
    std::vector<double> observation;       // envs * uavs * features (D27)
    std::vector<std::int32_t> collisions;  // envs
    std::vector<double> density;           // envs * grid * grid
    std::vector<double> reward;            // envs
    std::vector<std::uint8_t> terminated, truncated;  // envs (terminated is always 0: no terminal state)
    std::vector<std::uint64_t> step, episode_step;    // envs
    std::vector<double> time_s;                       // envs
    std::vector<std::uint32_t> vehicles, uncovered;   // envs
    std::vector<UavDetail> details;                   // envs * uavs
};

class VectorEnvironment {
public:
    // `envs` environments, environment i a copy of prototypes[i % size]
    // (all with one number of UAVs and one density grid), on `threads`
    // threads (0: the machine's cores). Each starts with the seed its
    // prototype would use first (`first_seed`).
    VectorEnvironment(std::span<const Environment* const> prototypes, std::size_t envs, std::size_t threads,
                      std::uint64_t first_seed);
    ~VectorEnvironment();
    VectorEnvironment(const VectorEnvironment&) = delete;
    VectorEnvironment& operator=(const VectorEnvironment&) = delete;

    std::size_t size() const noexcept { return m_envs.size(); }
    // The threads step() uses: the caller's and threads() - 1 others.
    std::size_t threads() const noexcept { return m_thread_count; }
    const Environment& env(std::size_t i) const { return m_envs.at(i); }
    const Batch& batch() const noexcept { return m_batch; }

    // Resets the environments whose mask entry is set (all with an empty
    // mask): environment i with seed base + i when a base is given, else
    // with its next seed; at start[i] when starts are given (one per
    // environment), else where its seed says; at positions (envs * U * 3)
    // when given, else where the config's policy has its UAVs.
    void reset(std::optional<std::uint64_t> base_seed, std::span<const std::uint8_t> mask,
               std::span<const std::int64_t> starts, std::span<const double> positions);

    // Steps every environment by its command (envs * U * 3), with the
    // next-step autoreset. Blocks until all are done.
    void step(std::span<const double> actions);

    // The asynchronous form: starts stepping the environments `ids` by their
    // commands (ids.size() * U * 3) and returns; recv() waits for them and
    // returns their ids in the order sent. An environment cannot be sent
    // twice before its recv, nor step() or reset() called before it. With
    // one thread, send() steps them before it returns. Calls from several
    // threads take turns.
    void send(std::span<const double> actions, std::span<const std::int64_t> ids);
    std::vector<std::int64_t> recv();

    struct Job;

private:
    void start(Job& job, bool caller_works);  // the pool starts it (runs it here without a pool)
    void execute(Job& job);                   // the pool and this thread, until done
    void run_items(Job& job, std::size_t part);
    static void run_item(Job& job, std::size_t k);
    void work(std::size_t worker);
    void do_step(std::size_t i, const double* action);
    void do_reset(std::size_t i, std::optional<std::uint64_t> seed, std::optional<std::uint64_t> start,
                  std::span<const double> positions);
    void record(std::size_t i);
    void wait_sent();
    void refuse_if_sent(const char* what) const;

    std::vector<Environment> m_envs;
    std::vector<std::uint64_t> m_next_seed;
    Batch m_batch;

    // The pool: a job is a list of environments and what to do with each.
    std::size_t m_thread_count = 1;
    std::vector<std::thread> m_threads;
    std::mutex m_mutex;  // one public call at a time
    std::atomic<std::uint64_t> m_generation{0};
    std::atomic<std::size_t> m_done{0};
    struct alignas(64) Range {
        std::atomic<std::uint64_t> range{0};  // a part's items not yet taken: end << 32 | next
    };
    std::unique_ptr<Range[]> m_ranges;
    std::atomic<bool> m_stop{false};
    Job* m_job = nullptr;

    // What send() started and recv() has not returned.
    std::vector<std::int64_t> m_sent;
    std::vector<double> m_sent_actions;
    std::vector<std::uint8_t> m_pending;
    std::unique_ptr<Job> m_async;
    bool m_in_flight = false;
    std::vector<std::exception_ptr> m_async_errors;  // of what was sent, until recv()
    std::vector<std::size_t> m_async_env_of;
};

} // namespace davn::pipeline
