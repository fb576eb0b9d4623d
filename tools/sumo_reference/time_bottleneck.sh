#!/bin/bash
# Serial timing of the bottleneck: libsumo (Python) vs plain sumo binary, 1041 steps (1 reset + 40 + 1000).
cd "$(dirname "$0")"
export SUMO_HOME=/usr/share/sumo
for F in 2300 2500; do
  for s in 1 2 3; do
    /usr/bin/python3 bottleneck.py run $F $s | /usr/bin/python3 -c "import json,sys; r=json.load(sys.stdin); print('libsumo F=%d seed=%d simStep-only %.3f s -> %.0f steps/s (%.3f ms/step); full loop %.3f s -> %.0f steps/s' % (r['F'],r['seed'],r['wall_simStep_s'],r['steps_per_s_simStep'],1000*r['wall_simStep_s']/1040,r['wall_loop_s'],r['steps_per_s_loop']))"
  done
  for s in 1 2 3; do
    t0=$(date +%s.%N)
    out=$(sumo -c bottleneck/bottleneck_${F}_plain.sumocfg --step-length 0.5 --no-step-log --time-to-teleport -1 \
      --collision.check-junctions true --seed $s --no-warnings true --duration-log.statistics true 2>&1)
    t1=$(date +%s.%N)
    echo "plain sumo F=$F seed=$s total wall $(echo "$t1 - $t0" | bc) s -> $(echo "scale=4; ($t1 - $t0)*1000/1040" | bc) ms/step; $(echo "$out" | grep -E 'Duration: [0-9.]+s|UPS|Inserted|Running' | tr -s ' ' | tr '\n' ';')"
  done
done
