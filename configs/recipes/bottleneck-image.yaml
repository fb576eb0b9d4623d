# configs/recipes/bottleneck-image.yaml: where `mtc reproduce` trains bottleneck/image differently from
# the paper (applied after the budget's training profile, before --set; docs/evaluation.md).
# Every key says why it deviates. A missing recipe file means no deviation.
env: bottleneck
train:
  precision: bf16  # CNN updates in bfloat16: about 3x the fp32 samples/s on two cores; the ring pixel policy learned as in fp32 (docs/training.md)
