"""The TensorBoard event files `mtc train` writes, read back by the real tensorboard
package's event reader: every scalar of every iteration, equal to progress.csv."""

import csv
import os
import subprocess

import pytest
from tensorboard.backend.event_processing.event_accumulator import EventAccumulator

CLI = os.environ.get("MTC_CLI")
TAGS = ["episode_reward_mean", "paper_metric_mean", "kl", "kl_coeff", "entropy", "policy_loss",
        "vf_loss", "total_loss", "samples_per_s", "eval_metric_mean"]


def csv_resolution(text):
    """Half a unit of the last digit progress.csv printed (it rounds to 6 significant
    digits, rates to 0.1)."""
    mantissa, _, exponent = text.lower().partition("e")
    decimals = len(mantissa.partition(".")[2])
    return 0.5 * 10.0 ** (-decimals + (int(exponent) if exponent else 0))


@pytest.mark.skipif(not CLI, reason="MTC_CLI (the mtc binary) is set by ctest")
def test_every_scalar_reads_back_in_tensorboard(tmp_path):
    out = tmp_path / "run"
    subprocess.run([CLI, "train", "ring", "--obs", "precise", "--profile", "fast",
                    "--iterations", "2", "--envs", "2", "--threads", "1", "--quiet",
                    "--set", "sim.warmup_steps=10", "--set", "sim.horizon_steps=40",
                    "--set", "train.minibatch=16", "--set", "train.eval_every=1",
                    "--set", "train.eval_envs=2", "--out", str(out)],
                   check=True, capture_output=True, timeout=300)
    events = [f for f in os.listdir(out) if f.startswith("events.out.tfevents.")]
    assert len(events) == 1
    acc = EventAccumulator(str(out), size_guidance={"scalars": 0})
    acc.Reload()
    assert sorted(acc.Tags()["scalars"]) == sorted(TAGS)
    with open(out / "progress.csv") as f:
        rows = list(csv.DictReader(f))
    assert [r["iteration"] for r in rows] == ["1", "2"]
    for tag in TAGS:
        scalars = acc.Scalars(tag)
        assert [s.step for s in scalars] == [1, 2], tag
        for s, row in zip(scalars, rows):
            want = float(row[tag])
            # The event file holds a float32, progress.csv the value rounded for print.
            tol = csv_resolution(row[tag]) + 1e-6 * abs(want)
            assert abs(s.value - want) <= tol, (tag, s.value, row[tag])
            assert s.wall_time > 1.7e9
