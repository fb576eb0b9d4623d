# configs/recipes/intersection-image.yaml: where `mtc reproduce` trains intersection/image
# differently from the paper (applied after the budget's training profile, before --set;
# docs/evaluation.md). Every key says why it deviates. Measured in results/learning/README.md
# (the same recipe as intersection-precise; the switches were ablated there).
env: intersection
action:
  # Letting the E/W queue cross takes an RV that stops on its approach and holds for
  # seconds (tools/probes: 12 -> 0 stopped). With accelerations, or with speed caps that
  # change every 0.1 s, no seed found it (12 stopped); with a speed cap held for 1 s, all did.
  kind: speed_cap
  range: [0.01, 20]  # up to the vehicles' top speed
  repeat: 10  # one decision per second: the cap (and its exploration noise) holds for 10 steps
train:
  episodes_per_batch: 60  # 40 decisions per episode: the batch stays at 2400 samples
