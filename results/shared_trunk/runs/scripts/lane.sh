#!/usr/bin/env bash
cd /work/main
for s in "$@"; do
  MTC=/work/exp/bin7/mtc EXTRA_SET="train.shared_trunk=true" bash /work/exp/sh/scripts/run.sh /work/exp/sh "$s"
done
