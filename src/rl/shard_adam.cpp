#include "rl/shard_adam.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "sim/fan_out.h"

namespace mtc::rl {
namespace {

// Up to 64: a distributed run needs a shard per rank at least (docs/distributed.md).
constexpr size_t kMaxShards = 64;

// Adam's constants for one parameter's step (the bias corrections depend on its step count).
struct Hyper {
  float b1, b2, one_minus_b1, one_minus_b2, step_size, sqrt_bc2, eps;
  float grad_scale;  // global-norm clipping (x 1.0f is exact)
};

// One contiguous stretch of one parameter: every pointer addresses the same elements.
struct Span {
  Hyper h{};
  float* p = nullptr;
  float* m = nullptr;
  float* v = nullptr;
  const float* grad32 = nullptr;       // the summed gradient, when precomputed
  const void* grads[kMaxShards] = {};  // else the shards' own gradients
  void* outs[kMaxShards] = {};         // replicas written here (nullptr: skipped)
  bool grads_bf16 = false, outs_bf16 = false;
  size_t shards = 0;
  int64_t begin = 0, end = 0;
};

inline float bf16_to_float(uint16_t h) {
  const uint32_t bits = static_cast<uint32_t>(h) << 16;
  float f;
  std::memcpy(&f, &bits, sizeof f);
  return f;
}

// Round to nearest even, as c10::BFloat16's conversion does (NaN stays a quiet NaN).
inline uint16_t float_to_bf16(float f) {
  uint32_t bits;
  std::memcpy(&bits, &f, sizeof bits);
  const uint32_t rounded = (bits + 0x7fffu + ((bits >> 16) & 1u)) >> 16;
  return static_cast<uint16_t>(f != f ? 0x7fc0u : rounded);
}

// The element loops, in chunks that stay in L1: sum the shards' gradients, the Adam update
// (torch::optim::Adam's formula, no weight decay, no amsgrad), the replicas' copies. Each
// loop is branch-free so that it vectorizes (this file is built with -fno-math-errno for
// the square root).
constexpr int64_t kChunk = 1024;

void sum_grads(const Span& s, int64_t at, int64_t n, float* g) {
  if (s.grad32) {
    std::memcpy(g, s.grad32 + at, sizeof(float) * static_cast<size_t>(n));
    return;
  }
  for (size_t k = 0; k < s.shards; ++k) {
    if (s.grads_bf16) {
      const uint16_t* src = static_cast<const uint16_t*>(s.grads[k]) + at;
      if (k == 0) {
        for (int64_t i = 0; i < n; ++i) g[i] = bf16_to_float(src[i]);
      } else {
        for (int64_t i = 0; i < n; ++i) g[i] += bf16_to_float(src[i]);
      }
    } else {
      const float* src = static_cast<const float*>(s.grads[k]) + at;
      if (k == 0) {
        for (int64_t i = 0; i < n; ++i) g[i] = src[i];
      } else {
        for (int64_t i = 0; i < n; ++i) g[i] += src[i];
      }
    }
  }
}

void adam(const Hyper& h, const float* g, int64_t n, float* __restrict p, float* __restrict m,
          float* __restrict v) {
  for (int64_t i = 0; i < n; ++i) {
    const float gi = g[i] * h.grad_scale;
    const float mi = h.b1 * m[i] + h.one_minus_b1 * gi;
    const float vi = h.b2 * v[i] + h.one_minus_b2 * gi * gi;
    m[i] = mi;
    v[i] = vi;
    p[i] -= h.step_size * mi / (std::sqrt(vi) / h.sqrt_bc2 + h.eps);
  }
}

void run_span(const Span& s) {
  float g[kChunk];
  for (int64_t at = s.begin; at < s.end; at += kChunk) {
    const int64_t n = std::min(kChunk, s.end - at);
    sum_grads(s, at, n, g);
    float* p = s.p + at;
    adam(s.h, g, n, p, s.m + at, s.v + at);
    for (size_t k = 0; k < s.shards; ++k) {
      if (!s.outs[k]) continue;
      if (s.outs_bf16) {
        uint16_t* dst = static_cast<uint16_t*>(s.outs[k]) + at;
        for (int64_t i = 0; i < n; ++i) dst[i] = float_to_bf16(p[i]);
      } else {
        std::memcpy(static_cast<float*>(s.outs[k]) + at, p, sizeof(float) * static_cast<size_t>(n));
      }
    }
  }
}

torch::optim::AdamParamState& adam_state(torch::optim::Adam& opt, const torch::Tensor& p) {
  // The key torch::optim::Adam itself uses; a missing state is created as its step() would.
  auto& states = opt.state();
  const std::string key = c10::guts::to_string(p.unsafeGetTensorImpl());
  auto it = states.find(key);
  if (it == states.end()) {
    auto st = std::make_unique<torch::optim::AdamParamState>();
    st->step(0);
    st->exp_avg(torch::zeros_like(p, at::MemoryFormat::Preserve));
    st->exp_avg_sq(torch::zeros_like(p, at::MemoryFormat::Preserve));
    it = states.emplace(key, std::move(st)).first;
  }
  return static_cast<torch::optim::AdamParamState&>(*it->second);
}

}  // namespace

namespace {

// Splits every span into `threads` equal stretches; stretch t of each runs on thread t (the
// arithmetic of an element does not depend on which thread updates it).
void run_spans(const std::vector<Span>& spans, int threads) {
  const int width = std::max(1, threads);
  auto work = [&](int t) {
    for (const Span& s : spans) {
      Span part = s;
      const int64_t n = s.end - s.begin;
      part.begin = s.begin + n * t / width;
      part.end = s.begin + n * (t + 1) / width;
      run_span(part);
    }
  };
  sim::fan_out(width, work);
}

}  // namespace

void shard_adam_step(torch::optim::Adam& opt, const std::vector<torch::Tensor>& master,
                     const std::vector<std::vector<torch::Tensor>>& replicas, int threads,
                     float grad_scale, const float* summed) {
  torch::NoGradGuard no_grad;
  const size_t shards = replicas.size();
  TORCH_CHECK(shards >= 1 && shards <= kMaxShards, "shard_adam_step: 1..64 shards");
  const auto& o = static_cast<const torch::optim::AdamOptions&>(opt.param_groups()[0].options());
  TORCH_CHECK(o.weight_decay() == 0.0 && !o.amsgrad(), "shard_adam_step: plain Adam only");
  const double b1 = std::get<0>(o.betas()), b2 = std::get<1>(o.betas());

  std::vector<Span> spans;
  std::vector<torch::Tensor> keep;  // precomputed gradients, alive until the loop ends
  std::vector<std::pair<size_t, size_t>> copy_after;  // (shard, param) not written in the loop
  size_t summed_at = 0;                               // parameter i's offset in `summed`
  for (size_t i = 0; i < master.size(); ++i) {
    const torch::Tensor& p = master[i];
    auto& st = adam_state(opt, p);
    st.step(st.step() + 1);
    TORCH_CHECK(
        p.is_contiguous() && st.exp_avg().is_contiguous() && st.exp_avg_sq().is_contiguous(),
        "shard_adam_step: contiguous fp32 master weights");
    Span s;
    s.p = p.data_ptr<float>();
    s.m = st.exp_avg().data_ptr<float>();
    s.v = st.exp_avg_sq().data_ptr<float>();
    s.shards = shards;
    s.end = p.numel();
    // The fused path reads the shards' gradients where they lie like the master tensor
    // (all but channels-last convolution weights); otherwise they are summed here first.
    const auto dtype = replicas[0][i].scalar_type();
    bool direct = summed == nullptr;
    for (size_t k = 0; k < shards && direct; ++k) {
      const auto& g = replicas[k][i].grad();
      direct = direct && g.defined() && g.is_contiguous() && g.scalar_type() == dtype;
    }
    if (summed) {
      s.grad32 = summed + summed_at;
      summed_at += static_cast<size_t>(p.numel());
    } else if (direct && (dtype == torch::kFloat32 || dtype == torch::kBFloat16)) {
      s.grads_bf16 = dtype == torch::kBFloat16;
      for (size_t k = 0; k < shards; ++k) s.grads[k] = replicas[k][i].grad().data_ptr();
    } else {
      torch::Tensor g = replicas[0][i].grad().to(torch::kFloat32).contiguous();
      for (size_t k = 1; k < shards; ++k) g.add_(replicas[k][i].grad().to(torch::kFloat32));
      s.grad32 = g.data_ptr<float>();
      keep.push_back(std::move(g));
    }
    s.outs_bf16 = dtype == torch::kBFloat16;
    const bool writable = dtype == torch::kFloat32 || dtype == torch::kBFloat16;
    for (size_t k = 0; k < shards; ++k) {
      const torch::Tensor& r = replicas[k][i];
      if (writable && r.is_contiguous() && r.scalar_type() == dtype) {
        s.outs[k] = r.data_ptr();
      } else {
        copy_after.emplace_back(k, i);
      }
    }
    const auto step = static_cast<double>(st.step());
    const double bc1 = 1.0 - std::pow(b1, step), bc2 = 1.0 - std::pow(b2, step);
    s.h = Hyper{static_cast<float>(b1),           static_cast<float>(b2),
                static_cast<float>(1.0 - b1),     static_cast<float>(1.0 - b2),
                static_cast<float>(o.lr() / bc1), static_cast<float>(std::sqrt(bc2)),
                static_cast<float>(o.eps()),      grad_scale};
    spans.push_back(s);
  }

  run_spans(spans, threads);
  for (const auto& [k, i] : copy_after) replicas[k][i].copy_(master[i]);
}

double summed_grad_norm(const std::vector<std::vector<torch::Tensor>>& replicas) {
  torch::NoGradGuard no_grad;
  double sq = 0.0;
  std::vector<float> g;
  for (size_t i = 0; i < replicas[0].size(); ++i) {
    std::vector<torch::Tensor> parts;  // the shards' gradients of parameter i, as fp32
    for (const auto& r : replicas) {
      if (r[i].grad().defined()) parts.push_back(r[i].grad().to(torch::kFloat32).contiguous());
    }
    if (parts.empty()) continue;
    const auto n = static_cast<size_t>(parts[0].numel());
    g.assign(parts[0].data_ptr<float>(), parts[0].data_ptr<float>() + n);
    for (size_t k = 1; k < parts.size(); ++k) {
      const float* src = parts[k].data_ptr<float>();
      for (size_t e = 0; e < n; ++e) g[e] += src[e];
    }
    for (size_t e = 0; e < n; ++e) sq += static_cast<double>(g[e]) * g[e];
  }
  return std::sqrt(sq);
}

double flat_grad_norm(const std::vector<float>& summed) {
  double sq = 0.0;
  for (const float g : summed) sq += static_cast<double>(g) * g;
  return std::sqrt(sq);
}

void broadcast_weights(const std::vector<torch::Tensor>& master,
                       const std::vector<std::vector<torch::Tensor>>& replicas) {
  torch::NoGradGuard no_grad;
  for (const auto& r : replicas) {
    for (size_t i = 0; i < master.size(); ++i) r[i].copy_(master[i]);
  }
}

}  // namespace mtc::rl
