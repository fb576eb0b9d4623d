#pragma once
// Benchmark cases of the bird's-eye-view renderer: one 84 x 84 frame per iteration in each
// environment, with the camera the environment uses (shared by `mtc_benchmarks` and
// `mtc bench`).
namespace mtc::bench {

// Registers render/ring, render/figure_eight, render/intersection, render/merge and
// render/bottleneck; each reports frames_per_s and ns_per_frame.
void register_render_cases();

}  // namespace mtc::bench
