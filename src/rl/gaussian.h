#pragma once
// The diagonal Gaussian action distribution of RLlib's TorchDiagGaussian: the network
// outputs means and log-stds; log-probabilities sum over action dimensions.
#include <torch/torch.h>

#include <cmath>

namespace mtc::rl {

inline torch::Tensor gaussian_logp(const torch::Tensor& mean, const torch::Tensor& log_std,
                                   const torch::Tensor& x) {
  const double half_log_2pi = 0.5 * std::log(2.0 * M_PI);
  auto z = (x - mean) * torch::exp(-log_std);
  return (-0.5 * z.pow(2) - log_std - half_log_2pi).sum(1);
}

inline torch::Tensor gaussian_entropy(const torch::Tensor& log_std) {
  return (log_std + 0.5 + 0.5 * std::log(2.0 * M_PI)).sum(1);
}

// KL(p || q), p the distribution that sampled (old), q the current one.
inline torch::Tensor gaussian_kl(const torch::Tensor& mean_p, const torch::Tensor& log_std_p,
                                 const torch::Tensor& mean_q, const torch::Tensor& log_std_q) {
  auto var_p = torch::exp(2.0 * log_std_p);
  auto var_q = torch::exp(2.0 * log_std_q);
  return (log_std_q - log_std_p + (var_p + (mean_p - mean_q).pow(2)) / (2.0 * var_q) - 0.5).sum(1);
}

}  // namespace mtc::rl
