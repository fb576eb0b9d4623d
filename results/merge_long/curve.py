"""One run's swept checkpoints on the grid (sections 2-3): per iteration, each pair's gain
"paper / honest" in %, the mean and the worst honest gain over the pairs.
  python3 curve.py EXP SEED RUN [STEP]    (EXP: this folder with sweeps.csv, or the experiment's)"""
import sys

from select_rules import PAIRS, swept  # (not "select": the standard library has one)


def main():
    exp, seed, run = sys.argv[1], int(sys.argv[2]), sys.argv[3]
    step = int(sys.argv[4]) if len(sys.argv) > 4 else 1
    t = swept(exp, seed, run)
    for it in sorted(t):
        if it % step:
            continue
        g = t[it]
        honest = [g[p][1] for p in PAIRS]
        print(it, " ".join(f"{g[p][0]:+5.1f}/{g[p][1]:+5.1f}" for p in PAIRS),
              f"mean honest {sum(honest) / 5:+.1f} min {min(honest):+.1f}")


if __name__ == "__main__":
    main()
