// SPDX-License-Identifier: MIT
#pragma once

// Every model parameter, with the report's values (and the readings fixed in
// MODEL-DECISIONS D1-D27) as defaults. Member paths are the config keys:
// `channel.eta_los_db` is Params::channel.eta_los_db.
//
// Units: every member name that ends in a unit suffix holds that unit.
// Inside the equations everything is SI (m, s, W, J, Hz, bit); the only
// non-SI members are the config-boundary ones, converted where the models
// read them (the step kernel converts once per step):
//   _db          additive loss in decibels
//   _dbm_per_hz  noise spectral density in dBm/Hz
//   _kmh         speed in km/h
//   _deg         angle in degrees
// Per-UAV values are vectors with one entry per UAV: uav.count of them (4
// by default), or a trajectory file's number of UAVs.

#include <cstddef>
#include "common/error.hpp"

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace davn::models {

// D13: which UAVs interfere with a D2V (and D2D) link.
enum class Interference {
    all,  // every other UAV's transmit power counts as interference
    none, // SINR = SNR
};

// D21: priority discipline at the UAV (class 1 = safety has priority).
enum class QueueDiscipline {
    preemptive,    // preemptive-resume (default)
    nonpreemptive, // textbook non-preemptive (the report's E[S2])
};

// D19/D21: where the mean service times come from.
enum class ServiceModel {
    soc,  // message bits / (cores * clock), Snapdragon 821 (default)
    rate, // E[B1] = E[B2] = 1 / service_rate_hz (the report's mu = 250)
};

// D29: how the UAVs move.
enum class Policy {
    report,          // the report's ellipses and height walk (D4-D7)
    hover,           // fixed points at height z0
    random_waypoint, // seeded waypoints in a box, with pauses
    greedy,          // toward the centroid of the uncovered vehicles (uses the trace)
    file,            // D28: the positions of a trajectory file, which a replay is given
};

// D2: the trace's sampling period, SUMO's step. Everything else about the
// traffic (the road, the mix of vehicles, the density) is the traffic
// stage's (traffic/, davn traffic), recorded in the trace it made.
struct ScenarioParams {
    double step_s = 0.4;
};

// D4-D8, D13, D17: the UAVs themselves.
struct UavParams {
    int count = 4;                   // D4, U: the number of UAVs (1 to max_uavs)
    std::vector<double> speeds_kmh = {5, 10, 20, 30}; // D5, horizontal speed per UAV
    double range_m = 500.0;          // D8, horizontal coverage radius R
    double tx_power_w = 0.28;        // D13, p = 280 mW (same for every UAV)
    double weight_n = 20.0;          // D17, W_uav for the climb work (0 = report)
};

// D4-D6 (report §3.2): ellipses and the vertical random walk; D29: the
// other policies.
struct TrajectoryParams {
    Policy policy = Policy::report;  // D29
    std::vector<double> center_x_m = {0.0, 637.0, 0.0, -637.0};   // D4
    std::vector<double> center_y_m = {637.0, 0.0, -637.0, 0.0};   // D4
    std::vector<double> semi_axis_a_m = {637.0, 637.0, 637.0, 637.0}; // D4, along x before rotation
    std::vector<double> semi_axis_b_m = {318.5, 318.5, 318.5, 318.5}; // D4, along y before rotation
    std::vector<double> rotation_deg = {0.0, 0.0, 0.0, 0.0};      // D4, counter-clockwise about the centre
    double z_min_m = 100.0;          // D6, Z = [z_min, z_max]
    double z_max_m = 150.0;          // D6
    double z0_m = 125.0;             // D6, start height
    double vertical_speed_kmh = 10.0; // D6, dz = v_vrt * step_s = 1.111 m
    double p_up = 0.5;               // D6, probability to try an up-move
    // D29 hover and greedy's start: points per UAV; empty: the ring at angles
    // 360 i / U degrees, radius hover_ring_radius_m.
    std::vector<double> hover_x_m = {};
    std::vector<double> hover_y_m = {};
    double hover_ring_radius_m = 637.0;   // D29, D1: the ring's middle line
    // D29 random-waypoint: the box [x_min, x_max, y_min, y_max] of waypoints
    // (the square around the ring) and the longest pause at one, uniform.
    std::vector<double> waypoint_box_m = {-700.0, 700.0, -700.0, 700.0};
    double pause_max_s = 10.0;
    // D28 policy file: the trajectory file's name (without folder) and the
    // sha256 of its bytes, as a record; the positions come with the file.
    std::string file;
    std::string file_sha256;
};

// D9-D15 (report §2.1): air-to-ground and air-to-air links.
struct ChannelParams {
    double carrier_frequency_hz = 2.4e9;  // D10, f_c
    double speed_of_light_mps = 3.0e8;    // D10, c
    double los_a = 14.39;                 // D9, environment constant a
    double los_b = 0.13;                  // D9, environment constant b (per degree)
    double eta_los_db = 1.0;              // D10
    double eta_nlos_db = 20.0;            // D10
    double eta_d2d_db = 1.0;              // D15
    double noise_density_dbm_per_hz = -174.0; // D12, N0
    double bandwidth_hz = 100.0e6;        // D12/D13, B
    Interference interference = Interference::all; // D13
    double message_size_bytes = 512.0;    // D14/D15/D22, S (UAV -> vehicle/UAV message)
};

// D16-D17 (report §2.2, Zeng, Xu, Zhang 2019): rotary-wing propulsion.
struct EnergyParams {
    double p0_w = 84.14;                 // D16, blade profile power (report; Zeng et al.: 79.86)
    double p1_w = 88.63;                 // D16, induced power in hover
    double tip_speed_mps = 120.0;        // D16, U_tip
    double induced_velocity_mps = 4.03;  // D16, v0, mean rotor induced velocity in hover
    double fuselage_drag_ratio = 0.6;    // D16, d0
    double air_density_kg_m3 = 1.225;    // D16, rho
    double rotor_solidity = 0.05;        // D16, s
    double rotor_disc_area_m2 = 0.503;   // D16, A
};

// D19-D21 (report §1.2): the two-class priority queue at each UAV.
struct QueueParams {
    QueueDiscipline discipline = QueueDiscipline::preemptive; // D21
    ServiceModel service = ServiceModel::soc;                 // D19
    double safety_rate_per_vehicle_hz = 0.2;  // D19, lambda1 = 0.2 * served vehicles
    double state_rate_per_vehicle_hz = 2.5;   // D19, lambda2 = 2.5 * served vehicles
    double safety_size_bytes = 512.0;         // D19/D22, s_1 (exponential service)
    double state_size_bytes = 32.0;           // D19/D22, s_2 (constant service)
    int soc_cores = 4;                        // D19, Snapdragon 821
    double soc_clock_hz = 2.15e9;             // D19, one bit per cycle per core
    double service_rate_hz = 250.0;           // D19, mu, used when service = rate
};

// D22-D23 (report eq. 1).
struct DelayParams {
    double deadline_s = 0.2;   // D23, T
};

// D24-D26: safety states from the trace columns.
struct SafetyParams {
    double leader_distance_m = 100.0;  // D24, leader must be within this gap
    double ttc_s = 3.0;                // D24, risky when gap / closing speed < ttc_s
    double blocking_distance_m = 25.0; // D25, bluelight reaction distance
};

struct Params {
    ScenarioParams scenario;
    UavParams uav;
    TrajectoryParams trajectory;
    ChannelParams channel;
    EnergyParams energy;
    QueueParams queue;
    DelayParams delay;
    SafetyParams safety;
};

// The most UAVs any placement may have (D28).
inline constexpr std::size_t max_uavs = 64;

// U, the number of UAVs: uav.count (a trajectory file's number of UAVs
// when the policy is file). Every per-UAV list a policy reads has U
// entries (validate() checks).
std::size_t uav_count(const Params& p) noexcept;

// Whether a policy places the UAVs itself (every policy but file).
bool seeded(Policy p) noexcept;

// A parameter outside what the models accept: "invalid value -3 for
// 'uav.range_m': must be > 0". A rule over two keys names the other key too,
// with the same problem said from its side, so that a config can blame the
// key its user set.
class ParamError : public UsageError {
public:
    struct Side {
        std::string key;   // "trajectory.z_min_m"
        std::string head;  // "invalid value 200 for 'trajectory.z_min_m'"
        std::string rule;  // "must be <= 'trajectory.z_max_m' (150)"
    };
    explicit ParamError(Side side, std::optional<Side> other = std::nullopt);
    const Side& side() const noexcept { return m_side; }
    const std::optional<Side>& other() const noexcept { return m_other; }

private:
    Side m_side;
    std::optional<Side> m_other;
};

// Checks ranges and consistency; throws ParamError naming the key.
void validate(const Params& p);

// Names used in config files and datasets, and their inverse (parse_* throw
// davn::UsageError naming `key` and the accepted words). The *_words lists
// hold every name in declaration order, for messages that suggest one.
std::string_view to_string(Interference v) noexcept;       // "all" | "none"
std::string_view to_string(QueueDiscipline v) noexcept;    // "preemptive" | "nonpreemptive"
std::string_view to_string(ServiceModel v) noexcept;       // "soc" | "rate"
std::string_view to_string(Policy v) noexcept;             // "report" | "hover" | "random-waypoint" | "greedy" | "file"
std::span<const std::string> interference_words() noexcept;
std::span<const std::string> queue_discipline_words() noexcept;
std::span<const std::string> service_model_words() noexcept;
std::span<const std::string> policy_words() noexcept;
Interference parse_interference(std::string_view word, std::string_view key = "channel.interference");
QueueDiscipline parse_queue_discipline(std::string_view word, std::string_view key = "queue.discipline");
ServiceModel parse_service_model(std::string_view word, std::string_view key = "queue.service");
Policy parse_policy(std::string_view word, std::string_view key = "trajectory.policy");

} // namespace davn::models
