// mtc_probe: hand-written RV controllers over the paper's evaluation grids, beside the
// all-HV baseline with the same environment seeds, as CSV on stdout. Usage:
//   mtc_probe figure_eight [FOE_M DECIDE_M STOP_M [REPEAT]]  (default 30 40 6 1)
//   mtc_probe figure_eight_explore                    (yielding on some approaches, with noise)
//   mtc_probe figure_eight_reward                     (the paper's reward vs its metric, r = 25)
//   mtc_probe intersection [STOP_M HOLD_S]            (default 30 5)
//   mtc_probe merge                                   (RVs slowing before the merges)
//   mtc_probe merge_cruise                            (RVs steering to one speed everywhere)
//   mtc_probe bottleneck                              (RV speed caps 4..23 m/s)
//   mtc_probe bottleneck_ideal                        (ideally spaced platoons, 8..22 m/s)
//   mtc_probe bottleneck_inflow                       (all-HV outflow, F 1500..2100 by 50)
//   mtc_probe ring                                    (the RV holding its speed or a target)
// Seeds 1000..1009 (the evaluation protocol's rollouts per setting: 10).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "probes.h"
#include "scenarios/bottleneck_bound.h"

namespace {

double arg(int argc, char** argv, int i, double fallback) {
  return argc > i ? std::atof(argv[i]) : fallback;
}

constexpr int kSeeds = 10;
using namespace mtc::probes;

// The yielding controller (FOE_M DECIDE_M STOP_M, one decision per REPEAT steps) vs never
// yielding over the radii.
int probe_figure_eight(int argc, char** argv) {
  const double foe = arg(argc, argv, 2, 30), decide = arg(argc, argv, 3, 40),
               stop = arg(argc, argv, 4, 6);
  const int repeat = static_cast<int>(arg(argc, argv, 5, 1));
  std::printf("radius_m,never_yields_mps,yields_mps,gain_pct,collisions\n");
  for (double r = 18; r <= 32; r += 2) {
    double base = 0, ctl = 0;
    long coll = 0;
    for (int s = 0; s < kSeeds; ++s) {
      base += figure_eight_yield(r, 0, 0, 0, 1000 + s).mean_speed_mps;
      const ProbeResult p = figure_eight_yield(r, foe, decide, stop, 1000 + s, 1.0, 0.0, repeat);
      ctl += p.mean_speed_mps;
      coll += p.collisions;
    }
    std::printf("%.0f,%.3f,%.3f,%+.1f,%ld\n", r, base / kSeeds, ctl / kSeeds,
                100.0 * (ctl / base - 1.0), coll);
  }
  return 0;
}

int probe_figure_eight_explore(int /*argc*/, char** /*argv*/) {
  // What a stochastic policy near the yielding controller would see (r = 25): the mean
  // speed when it yields on only some approaches, and with exploration noise on top.
  std::printf("yield_prob,noise_mps2,mean_speed_mps,std_mps,collisions\n");
  const int n = 40;
  for (const double noise : {0.0, 0.5, 1.0, 2.0}) {
    for (const double p : {0.0, 0.25, 0.5, 0.75, 1.0}) {
      double v = 0, v2 = 0;
      long coll = 0;
      for (int s = 0; s < n; ++s) {
        const ProbeResult r = figure_eight_yield(25, 30, 40, 6, 1000 + s, p, noise);
        v += r.mean_speed_mps, v2 += r.mean_speed_mps * r.mean_speed_mps;
        coll += r.collisions;
      }
      const double m = v / n;
      std::printf("%.2f,%.1f,%.3f,%.3f,%ld\n", p, noise, m,
                  std::sqrt(std::max(0.0, v2 / n - m * m)), coll);
    }
  }
  return 0;
}

int probe_figure_eight_reward(int /*argc*/, char** /*argv*/) {
  // Which controllers the paper's desired-velocity reward prefers, beside their mean speed.
  std::printf("controller,mean_speed_mps,episode_return\n");
  auto row = [&](const char* name, auto run) {
    double v = 0, ret = 0;
    for (int s = 0; s < kSeeds; ++s) {
      const ProbeResult p = run(1000 + s);
      v += p.mean_speed_mps, ret += p.episode_return;
    }
    std::printf("%s,%.3f,%.1f\n", name, v / kSeeds, ret / kSeeds);
  };
  row("never_yields", [](uint64_t s) { return figure_eight_yield(25, 0, 0, 0, s); });
  row("yields", [](uint64_t s) { return figure_eight_yield(25, 30, 40, 6, s); });
  row("random_caps_mean0_std0.5",
      [](uint64_t s) { return figure_eight_random_caps(25, 0.0, 0.5, s); });
  row("constant_cap_7.5", [](uint64_t s) { return figure_eight_random_caps(25, 0.0, 0.0, s); });
  return 0;
}

// RVs holding STOP_M before the junction for HOLD_S vs never holding.
int probe_intersection(int argc, char** argv) {
  const double stop = arg(argc, argv, 2, 30), hold = arg(argc, argv, 3, 5);
  std::printf("controller,mean_speed_mps,ew_stopped,collisions\n");
  for (const double h : {0.0, hold}) {
    double speed = 0, ew = 0;
    long coll = 0;
    for (int s = 0; s < kSeeds; ++s) {
      const ProbeResult p = intersection_hold(stop, h, 1000 + s);
      speed += p.mean_speed_mps;
      ew += p.ew_stopped;
      coll += p.collisions;
    }
    std::printf("%s,%.3f,%.1f,%ld\n", h > 0 ? "hold" : "never_holds", speed / kSeeds, ew / kSeeds,
                coll);
  }
  return 0;
}

int probe_merge(int /*argc*/, char** /*argv*/) {
  // The paper's five inflow pairs; RVs slowing to V m/s in the last Z m before each merge.
  std::printf(
      "inflow_vph,ramp_vph,zone_m,target_mps,mean_speed_mps,base_mps,gain_pct,collisions,"
      "episode_return,base_return\n");
  const double pairs[5][2] = {{1100, 200}, {1300, 100}, {1300, 200}, {1500, 200}, {1500, 300}};
  for (const auto& fm : pairs) {
    double base = 0, base_ret = 0;
    for (int s = 0; s < kSeeds; ++s) {
      const ProbeResult p = merge_slow(fm[0], fm[1], 0, 0, 1000 + s);
      base += p.mean_speed_mps, base_ret += p.episode_return;
    }
    for (const double zone : {-1.0, 50.0, 100.0}) {
      for (const double target : {5.0, 10.0, 15.0}) {
        if (zone < 0 && target != 5.0) continue;
        double v = 0, ret = 0;
        long coll = 0;
        for (int s = 0; s < kSeeds; ++s) {
          const ProbeResult p = merge_slow(fm[0], fm[1], zone, target, 1000 + s);
          v += p.mean_speed_mps, coll += p.collisions, ret += p.episode_return;
        }
        std::printf("%.0f,%.0f,%.0f,%.0f,%.3f,%.3f,%+.1f,%ld,%.1f,%.1f\n", fm[0], fm[1], zone,
                    target, v / kSeeds, base / kSeeds, 100.0 * (v / base - 1.0), coll, ret / kSeeds,
                    base_ret / kSeeds);
      }
    }
  }
  return 0;
}

int probe_merge_cruise(int /*argc*/, char** /*argv*/) {
  // The paper's five inflow pairs; RVs steering to V m/s everywhere, accelerating by at most
  // A m/s^2 (A = 0: a speed cap of V, the RV's IDM below it). Against all-HV on the same seeds, by
  // the in-network speed and counting the vehicles waiting to enter at speed 0.
  std::printf(
      "inflow_vph,ramp_vph,target_mps,accel_cap_mps2,mean_speed_mps,base_mps,gain_pct,"
      "with_backlog_mps,base_with_backlog_mps,with_backlog_gain_pct,backlog,base_backlog,"
      "collisions\n");
  const double pairs[5][2] = {{1100, 200}, {1300, 100}, {1300, 200}, {1500, 200}, {1500, 300}};
  for (const auto& fm : pairs) {
    double base = 0, base_wb = 0, base_bl = 0;
    for (int s = 0; s < kSeeds; ++s) {
      const ProbeResult m = merge_cruise(fm[0], fm[1], 0, 0, 1000 + s, true);
      base += m.mean_speed_mps, base_wb += m.mean_speed_with_backlog_mps, base_bl += m.backlog;
    }
    for (const double target : {10.0, 12.5, 15.0, 17.5, 20.0, 22.5, 25.0, 30.0}) {
      for (const double cap : {0.0, 0.25, 0.5, 1.5}) {
        double v = 0, wb = 0, bl = 0;
        long coll = 0;
        for (int s = 0; s < kSeeds; ++s) {
          const ProbeResult p = merge_cruise(fm[0], fm[1], target, cap, 1000 + s);
          v += p.mean_speed_mps, wb += p.mean_speed_with_backlog_mps, bl += p.backlog;
          coll += p.collisions;
        }
        std::printf("%.0f,%.0f,%.1f,%.2f,%.3f,%.3f,%+.1f,%.3f,%.3f,%+.1f,%.1f,%.1f,%ld\n", fm[0],
                    fm[1], target, cap, v / kSeeds, base / kSeeds, 100.0 * (v / base - 1.0),
                    wb / kSeeds, base_wb / kSeeds, 100.0 * (wb / base_wb - 1.0), bl / kSeeds,
                    base_bl / kSeeds, coll);
      }
    }
  }
  return 0;
}

// RV speed caps at the paper's two inflows (the outflow in mean_speed_mps's place).
int probe_bottleneck(int /*argc*/, char** /*argv*/) {
  std::printf("inflow_vph,rv_cap_mps,outflow_vph,collisions\n");
  for (const double f : {2300.0, 2500.0}) {
    for (const double cap : {4.0, 6.0, 8.0, 10.0, 12.0, 15.0, 18.0, 23.0}) {
      double out = 0;
      long coll = 0;
      for (int s = 0; s < kSeeds; ++s) {
        const ProbeResult p = bottleneck_cap(f, cap, 1000 + s);
        out += p.mean_speed_mps;
        coll += p.collisions;
      }
      std::printf("%.0f,%.0f,%.1f,%ld\n", f, cap, out / kSeeds, coll);
    }
  }
  return 0;
}

// The zippers' throughput with ideal spacing (an upper bound on what control can gain):
// platoons at speed v over seeds 1000..1009 (the fleet's draw), beside the analytic flow of
// one lane at equilibrium spacing.
int probe_bottleneck_ideal(int /*argc*/, char** /*argv*/) {
  std::printf(
      "speed_mps,lane_flow_vph,placed_flow_vph,zipper_flow_vph,zipper_flow_min_vph,"
      "min_speed_mps,collisions\n");
  for (double v = 8; v <= 22; v += 1) {
    double placed = 0, zipper = 0, worst = 1e9, min_speed = v;
    long coll = 0;
    for (int s = 0; s < kSeeds; ++s) {
      const mtc::scenarios::IdealPlatoon p = mtc::scenarios::bottleneck_ideal_platoon(v, 1000 + s);
      placed += p.placed_flow_vph / kSeeds;
      zipper += p.zipper_flow_vph / kSeeds;
      worst = std::min(worst, p.zipper_flow_vph);
      min_speed = std::min(min_speed, p.min_speed_mps);
      coll += p.collisions;
    }
    std::printf("%.0f,%.1f,%.1f,%.1f,%.1f,%.2f,%ld\n", v,
                mtc::scenarios::bottleneck_lane_flow_vph({}, v), placed, zipper, worst, min_speed,
                coll);
  }
  return 0;
}

// All-HV outflow over a fine inflow grid around the zippers' capacity (seeds 1000..1009):
// the most any metering of the inflow could get out of the merges as the HVs drive them.
int probe_bottleneck_inflow(int /*argc*/, char** /*argv*/) {
  std::printf("inflow_vph,outflow_mean_vph,outflow_min_vph,outflow_max_vph,backlog_mean\n");
  for (double f = 1500; f <= 2100; f += 50) {
    double mean = 0, lo = 1e9, hi = 0, backlog = 0;
    for (int s = 0; s < kSeeds; ++s) {
      const ProbeResult p = bottleneck_cap(f, -1.0, 1000 + s);
      mean += p.mean_speed_mps / kSeeds;
      lo = std::min(lo, p.mean_speed_mps);
      hi = std::max(hi, p.mean_speed_mps);
      backlog += static_cast<double>(p.backlog) / kSeeds;
    }
    std::printf("%.0f,%.1f,%.1f,%.1f,%.1f\n", f, mean, lo, hi, backlog);
  }
  return 0;
}

// The IDM uniform-flow speed of the ring's 22 evenly spaced 5 m vehicles (v0 30 m/s, T 1 s,
// s0 2 m, delta 4; the network is L + 0.4 m long with its junction lanes): 4.834 m/s at
// L = 260 (docs/dynamics.md; results/speedometer/fresh_table.py computes the same).
double ring_uniform_flow(double length_m) {
  const double gap = (length_m + 0.4 - 22 * 5.0) / 22;
  double lo = 0.0, hi = 30.0 * (1 - 1e-12);
  for (int i = 0; i < 200; ++i) {
    const double mid = 0.5 * (lo + hi);
    const double need = (2.0 + mid * 1.0) / std::sqrt(1 - std::pow(mid / 30.0, 4));
    (need < gap ? lo : hi) = mid;
  }
  return lo;
}

int probe_ring(int /*argc*/, char** /*argv*/) {
  // The paper's 7 ring lengths: the RV as an HV (all-HV), asking for zero acceleration
  // throughout ("hold"), and steering to a fixed fraction of the uniform-flow speed.
  std::printf(
      "length_m,uniform_flow_mps,controller,mean_speed_mps,pct_of_uniform_flow,collisions\n");
  for (const double length : {290.0, 275.0, 259.0, 244.0, 232.0, 220.0, 210.0}) {
    const double uf = ring_uniform_flow(length);
    auto row = [&](const char* name, double target, bool all_hv) {
      double v = 0;
      long coll = 0;
      for (int s = 0; s < kSeeds; ++s) {
        const ProbeResult p = ring_cruise(length, target, 1000 + s, all_hv);
        v += p.mean_speed_mps, coll += p.collisions;
      }
      std::printf("%.0f,%.3f,%s,%.3f,%.1f,%ld\n", length, uf, name, v / kSeeds,
                  100.0 * v / kSeeds / uf, coll);
    };
    row("all_hv", 0.0, true);
    row("hold", -1.0, false);
    row("target_0.9_uf", 0.9 * uf, false);
    row("target_1.0_uf", uf, false);
  }
  return 0;
}

struct Probe {
  const char* name;
  int (*run)(int argc, char** argv);
};
constexpr Probe kProbes[] = {{"ring", probe_ring},
                             {"figure_eight", probe_figure_eight},
                             {"figure_eight_explore", probe_figure_eight_explore},
                             {"figure_eight_reward", probe_figure_eight_reward},
                             {"intersection", probe_intersection},
                             {"merge", probe_merge},
                             {"merge_cruise", probe_merge_cruise},
                             {"bottleneck", probe_bottleneck},
                             {"bottleneck_ideal", probe_bottleneck_ideal},
                             {"bottleneck_inflow", probe_bottleneck_inflow}};

}  // namespace

int main(int argc, char** argv) {
  const std::string name = argc > 1 ? argv[1] : "";
  std::string names;
  for (const Probe& p : kProbes) {
    if (name == p.name) return p.run(argc, argv);
    names += std::string(names.empty() ? "" : "|") + p.name;
  }
  std::fprintf(stderr, "usage: mtc_probe %s [parameters]\n", names.c_str());
  return 2;
}
