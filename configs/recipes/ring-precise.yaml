# configs/recipes/ring-precise.yaml: where `mtc reproduce` trains ring/precise differently from the
# paper (applied after the budget's training profile, before --set; docs/evaluation.md).
# Every key says why it deviates. A missing recipe file means no deviation.
env: ring
reward:
  speed_weight: 0.2  # the reference's speed scale: with the paper's printed 1 the precise policy settles near all-HV (docs/paper-vs-reference.md row 10, results/training/README.md)
