#!/usr/bin/env python3
"""The scaling table of docs/distributed.md, modelled from bench/distributed.sh's measurement.

Weak scaling: every host is the measured machine running one rank x 2 threads on its own
6 envs, and the run grows with the hosts (envs, minibatch and train.sgd_shards = 2 per
host), so each host's compute per iteration stays the measured 1 x 2 time and the number
of minibatches per iteration stays the same. The collectives block (nothing overlaps them),
and each costs its bytes over the link plus (N - 1) latencies:

- rollout all-gather, per iteration: each rank receives the other ranks' samples,
  (N - 1) x B x b bytes (B samples per host, b bytes per sample);
- the ordered all-reduce, per minibatch (rl/shard_reduce.h, 2 shards per rank): the
  all-to-all sends 2 x P / N floats to each of the N - 1 others, the all-gather receives
  P / N floats from each: 3 x 4 P (N - 1) / N bytes.

usage: bench/distributed_model.py bench/results/amd-epyc-2cpu/distributed.csv
       MINIBATCHES_PER_ITERATION BYTES_PER_SAMPLE
"""
import csv
import sys

LATENCY_S = 50e-6  # one TCP message on a LAN, assumed


def main():
    path, minibatches, sample_bytes = sys.argv[1], int(sys.argv[2]), float(sys.argv[3])
    rows = {r["case"]: r for r in csv.DictReader(open(path))}
    one = rows["ring_image/1x2"]
    compute = float(one["s_per_iteration"])
    params = int(one["parameters"])
    samples = int(one["samples_per_iteration"])
    print(f"measured on one host (1 x 2): {compute:.2f} s per iteration, {samples} samples, "
          f"{params} parameters, {minibatches} minibatches per iteration, "
          f"{sample_bytes:.0f} bytes per sample")
    print()
    print("| hosts | link | rollout all-gather per rank | all-reduce per minibatch per rank "
          "| communication s/iteration | s/iteration | samples/s | efficiency |")
    print("|---|---|---|---|---|---|---|---|")
    for hosts in (4, 16, 64):
        for gbit in (10, 25):
            bw = gbit * 1e9 / 8
            rollout_bytes = (hosts - 1) * samples * sample_bytes
            reduce_bytes = 3 * 4 * params * (hosts - 1) / hosts
            comm = (rollout_bytes / bw + (hosts - 1) * LATENCY_S +
                    minibatches * (reduce_bytes / bw + 2 * (hosts - 1) * LATENCY_S))
            total = compute + comm
            print(f"| {hosts} | {gbit} Gbit/s | {rollout_bytes / 1e6:.0f} MB | "
                  f"{reduce_bytes / 1e6:.1f} MB | {comm:.2f} | {total:.2f} | "
                  f"{hosts * samples / total:.0f} | {compute / total:.0%} |")


if __name__ == "__main__":
    main()
