#pragma once
// PPO's adaptive KL penalty as RLlib 1.5 updates it after each training iteration:
// coefficient x1.5 when the sampled KL exceeds twice the target, x0.5 below half of it.
namespace mtc::rl {

class KlController {
 public:
  KlController(double initial_coeff = 0.2, double target = 0.02)
      : coeff_(initial_coeff), target_(target) {}
  // Returns the coefficient for the next iteration.
  double update(double sampled_kl) {
    if (sampled_kl > 2.0 * target_) {
      coeff_ *= 1.5;
    } else if (sampled_kl < 0.5 * target_) {
      coeff_ *= 0.5;
    }
    return coeff_;
  }
  double coeff() const { return coeff_; }
  void set_coeff(double c) { coeff_ = c; }  // restored from checkpoints
  double target() const { return target_; }

 private:
  double coeff_, target_;
};

}  // namespace mtc::rl
