#!/usr/bin/env bash
# waits for the first arm's lanes, then the shared trunk + reward scale arm
while pgrep -f "scripts/lane.sh" > /dev/null; do sleep 10; done
cd /work/main
for s in "$@"; do
  MTC=/work/exp/bin7/mtc EXTRA_SET="train.shared_trunk=true train.reward_scale=0.01" bash /work/exp/sh/scripts/run.sh /work/exp/shrs "$s"
done
