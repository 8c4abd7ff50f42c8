#include "networks/nn_torch.h"

#include <ATen/CPUGeneratorImpl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "covnav/core/atomic_file.h"
#include "covnav/core/error.h"
#include "covnav/core/progress.h"
#include "covnav/prediction/resampling.h"
#include "model_file_checks.h"

namespace covnav::prediction::detail {

namespace fs = std::filesystem;

namespace {
torch::Tensor fromVector(const std::vector<float>& v, std::vector<int64_t> shape) {
  return torch::from_blob(const_cast<float*>(v.data()), shape, torch::kFloat32).clone();
}

std::map<std::string, torch::Tensor> namedState(torch::nn::Module& m) {
  std::map<std::string, torch::Tensor> out;
  for (const auto& p : m.named_parameters(true)) out[p.key()] = p.value();
  for (const auto& b : m.named_buffers(true)) out[b.key()] = b.value();
  return out;
}

void writeState(torch::serialize::OutputArchive& a, torch::nn::Module& m) {
  for (auto& [k, v] : namedState(m)) a.write(k, v.detach());
}

std::map<std::string, torch::Tensor> cloneState(torch::nn::Module& m) {
  std::map<std::string, torch::Tensor> out;
  for (auto& [k, v] : namedState(m)) out[k] = v.detach().clone();
  return out;
}

void assignState(torch::nn::Module& m, const std::map<std::string, torch::Tensor>& s) {
  torch::NoGradGuard ng;
  for (auto& [k, v] : namedState(m)) v.copy_(s.at(k));
}

void readState(torch::serialize::InputArchive& a, torch::nn::Module& m, const std::string& path) {
  torch::NoGradGuard ng;
  for (auto& [k, v] : namedState(m)) {
    torch::Tensor t;
    if (!a.try_read(k, t)) throw Error(path + ": model file lacks tensor '" + k + "'");
    if (t.sizes() != v.sizes()) {
      throw Error(path + ": tensor '" + k + "' has shape " + c10::str(t.sizes()) +
                  ", the model expects " + c10::str(v.sizes()));
    }
    v.copy_(t);
  }
}

void atomicSave(torch::serialize::OutputArchive& a, const std::string& path) {
  core::writeFileAtomicWith(path, [&](const std::string& tmp) {
    try {
      a.save_to(tmp);
    } catch (const c10::Error& e) {
      throw Error(path + ": cannot write model file: " + e.what_without_backtrace());
    }
  });
}

torch::serialize::InputArchive openArchive(const std::string& path) {
  // covnav's own checks (size, zip structure, version record) before libtorch reads the bytes.
  checkModelArchiveFile(path);
  torch::serialize::InputArchive a;
  try {
    a.load_from(path);
  } catch (const c10::Error& e) {
    throw Error(path + ": not a readable covnav model file (truncated or foreign): " +
                std::string(e.what_without_backtrace()).substr(0, 200));
  } catch (const std::exception& e) {
    throw Error(path + ": not a readable covnav model file: " + e.what());
  }
  return a;
}
}  // namespace

Batch toBatch(const SampleSet& s) {
  const int64_t n = static_cast<int64_t>(s.size), T = s.T(), K = s.K(), P = s.P();
  Batch b;
  b.obs = fromVector(s.obs, {n, T, 2});
  b.obs_mask = fromVector(s.obs_mask, {n, T});
  b.nb = fromVector(s.nb, {n, K, T, 2});
  b.nb_mask = fromVector(s.nb_mask, {n, K, T});
  if (!s.fut.empty()) b.fut = fromVector(s.fut, {n, P, 2});
  if (!s.base.empty()) b.base = fromVector(s.base, {n, P, 2});
  b.shift = fromVector(s.horizon_shift, {n});
  return b;
}

Batch slice(const Batch& b, const torch::Tensor& idx) {
  Batch o;
  o.obs = b.obs.index_select(0, idx);
  o.obs_mask = b.obs_mask.index_select(0, idx);
  o.nb = b.nb.index_select(0, idx);
  o.nb_mask = b.nb_mask.index_select(0, idx);
  if (b.fut.defined()) o.fut = b.fut.index_select(0, idx);
  if (b.base.defined()) o.base = b.base.index_select(0, idx);
  o.shift = b.shift.index_select(0, idx);
  return o;
}

Batch rotate(const Batch& b, const torch::Tensor& angles) {
  const auto c = torch::cos(angles), s = torch::sin(angles);
  // R [B,2,2] acting on row vectors: p' = p R^T.
  const auto rt = torch::stack({torch::stack({c, s}, -1), torch::stack({-s, c}, -1)}, 1);
  auto rot = [&](const torch::Tensor& x) {
    if (!x.defined()) return x;
    const auto shape = x.sizes().vec();
    const auto flat = x.reshape({shape[0], -1, 2});
    return torch::bmm(flat, rt).reshape(shape);
  };
  Batch o = b;
  o.obs = rot(b.obs);
  o.nb = rot(b.nb);
  o.fut = rot(b.fut);
  o.base = rot(b.base);
  return o;
}

Batch truncateHistories(const Batch& b, double p, torch::Generator& gen) {
  const int64_t n = b.size(), T = b.obs.size(1);
  const auto u = torch::rand({n}, gen);
  const auto keep = torch::randint(2, T, {n}, gen);  // keep in [2, T-1]
  const auto slots = torch::arange(T).unsqueeze(0);  // [1,T]
  const auto kept = (slots >= (T - keep).unsqueeze(1)) | (u >= p).unsqueeze(1);
  Batch o = b;
  o.obs_mask = b.obs_mask * kept.to(torch::kFloat32);
  o.obs = b.obs * o.obs_mask.unsqueeze(-1);
  return o;
}

std::pair<torch::Tensor, torch::Tensor> differences(const torch::Tensor& pos,
                                                    const torch::Tensor& mask, double dt) {
  const auto zeros_p = torch::zeros_like(pos.narrow(1, 0, 1));
  const auto zeros_m = torch::zeros_like(mask.narrow(1, 0, 1));
  const auto vm = torch::cat(
      {zeros_m, mask.narrow(1, 1, mask.size(1) - 1) * mask.narrow(1, 0, mask.size(1) - 1)}, 1);
  const auto v =
      torch::cat(
          {zeros_p, (pos.narrow(1, 1, pos.size(1) - 1) - pos.narrow(1, 0, pos.size(1) - 1)) / dt},
          1) *
      vm.unsqueeze(-1);
  const auto am =
      torch::cat({zeros_m, vm.narrow(1, 1, vm.size(1) - 1) * vm.narrow(1, 0, vm.size(1) - 1)}, 1);
  const auto a =
      torch::cat({zeros_p, (v.narrow(1, 1, v.size(1) - 1) - v.narrow(1, 0, v.size(1) - 1)) / dt},
                 1) *
      am.unsqueeze(-1);
  return {v, a};
}

NamedWeights namedWeights(const torch::nn::Module& module) {
  NamedWeights out;
  auto add = [&out](const std::string& name, const torch::Tensor& tensor) {
    const auto t = tensor.detach().to(torch::kCPU, torch::kFloat32).contiguous();
    if (t.dim() == 1) {
      out[name] = Eigen::Map<const NnMatrix>(t.data_ptr<float>(), t.size(0), 1);
    } else if (t.dim() == 2) {
      // Row-major [r, c] seen as column-major [c, r], transposed.
      out[name] = Eigen::Map<const NnMatrix>(t.data_ptr<float>(), t.size(1), t.size(0)).transpose();
    } else {
      throw Error("namedWeights: '" + name + "' has " + std::to_string(t.dim()) + " dimensions");
    }
  };
  for (const auto& p : module.named_parameters(true)) add(p.key(), p.value());
  for (const auto& b : module.named_buffers(true)) add(b.key(), b.value());
  return out;
}

void saveModelFile(const std::string& path, const nlohmann::json& meta, torch::nn::Module& module) {
  torch::serialize::OutputArchive a;
  writeState(a, module);
  a.write("covnav_meta", c10::IValue(meta.dump()));
  atomicSave(a, path);
}

nlohmann::json readModelMeta(const std::string& path, const std::string& model,
                             const std::string& split) {
  auto a = openArchive(path);
  c10::IValue v;
  if (!a.try_read("covnav_meta", v) || !v.isString()) {
    throw Error(path + ": not a covnav model file (no covnav metadata)");
  }
  return checkModelMeta(path, v.toStringRef(), model, split);
}

void loadModelWeights(const std::string& path, torch::nn::Module& module) {
  auto a = openArchive(path);
  readState(a, module, path);
}

TrainLoopResult runTrainLoop(
    torch::nn::Module& module, const Batch& train,
    const std::function<torch::Tensor(const Batch&, torch::Generator&, int)>& batch_loss,
    const std::function<double()>& validate, const TrainLoopConfig& cfg) {
  return runTrainLoop(
      module, train.size(),
      [&](const torch::Tensor& idx, torch::Generator& gen, int epoch) {
        return batch_loss(slice(train, idx), gen, epoch);
      },
      validate, cfg);
}

namespace {

/// The loop's state between epochs: what a checkpoint records beside the weights.
struct LoopState {
  double best = std::numeric_limits<double>::infinity();
  double lr = 0.0;
  int bad = 0, lr_bad = 0, start_epoch = 0;
  std::map<std::string, torch::Tensor> best_state;
};

/// Sets the learning rate of every parameter group of `opt`.
void setLearningRate(torch::optim::Adam& opt, double lr) {
  for (auto& g : opt.param_groups()) {
    static_cast<torch::optim::AdamOptions&>(g.options()).lr(lr);
  }
}

/// Restores the module, the best weights, the optimizer and the loop state from the
/// checkpoint at cfg.checkpoint_path; the next epoch to run goes to s.start_epoch.
void resumeFromCheckpoint(torch::nn::Module& module, torch::optim::Adam& opt,
                          const TrainLoopConfig& cfg, LoopState& s, TrainLoopResult& res) {
  auto a = openArchive(cfg.checkpoint_path);
  c10::IValue sv;
  if (!a.try_read("loop_state", sv) || !sv.isString()) {
    throw Error(cfg.checkpoint_path + ": not a covnav training checkpoint");
  }
  const auto st = nlohmann::json::parse(sv.toStringRef());
  torch::serialize::InputArchive ma, ba, oa;
  a.read("model", ma);
  a.read("best", ba);
  a.read("optim", oa);
  readState(ma, module, cfg.checkpoint_path);
  {
    // Best weights: load through the module, then restore the current ones.
    const auto current = cloneState(module);
    readState(ba, module, cfg.checkpoint_path);
    s.best_state = cloneState(module);
    assignState(module, current);
  }
  opt.load(oa);
  s.start_epoch = st.at("epoch").get<int>() + 1;
  s.best = st.at("best_val").get<double>();
  res.best_epoch = st.at("best_epoch").get<int>();
  s.bad = st.at("bad").get<int>();
  s.lr_bad = st.at("lr_bad").get<int>();
  s.lr = st.at("lr").get<double>();
  res.resumed = true;
  std::fprintf(stderr, "%s: resumed from %s at epoch %d (best val %.4f)\n", cfg.label.c_str(),
               cfg.checkpoint_path.c_str(), s.start_epoch + 1, s.best);
}

/// One epoch of Adam steps over the mini-batches of `perm` (gradients clipped at norm 5), the
/// running mean loss on `bar`; returns the sum of the batch losses.
double trainEpoch(
    torch::nn::Module& module, torch::optim::Adam& opt, const torch::Tensor& perm, int64_t n,
    int64_t nb, int64_t batch_size,
    const std::function<torch::Tensor(const torch::Tensor&, torch::Generator&, int)>& batch_loss,
    torch::Generator& gen, int epoch, core::ProgressBar& bar) {
  module.train();
  double loss_sum = 0.0;
  for (int64_t b = 0; b < nb; ++b) {
    const auto idx = perm.slice(0, b * batch_size, std::min(n, (b + 1) * batch_size));
    const auto loss = batch_loss(idx, gen, epoch);
    opt.zero_grad();
    loss.backward();
    torch::nn::utils::clip_grad_norm_(module.parameters(), 5.0);
    opt.step();
    loss_sum += loss.item<double>();
    char st[96];
    std::snprintf(st, sizeof st, "loss %.4f", loss_sum / static_cast<double>(b + 1));
    bar.update(static_cast<std::size_t>(b + 1), st);
  }
  return loss_sum;
}

/// The validation metric with the module in eval mode and no gradients; it must be finite.
double validateEpoch(torch::nn::Module& module, const std::function<double()>& validate,
                     const std::string& label) {
  module.eval();
  double val;
  {
    torch::NoGradGuard ng;
    val = validate();
  }
  if (!std::isfinite(val)) throw Error(label + ": validation metric is not finite");
  return val;
}

/// After epoch `epoch`'s validation: keeps the weights of a new best, else counts the epoch
/// toward early stopping and halves the learning rate after cfg.lr_patience such epochs.
void recordValidation(double val, int epoch, torch::nn::Module& module, torch::optim::Adam& opt,
                      const TrainLoopConfig& cfg, LoopState& s, TrainLoopResult& res) {
  if (val < s.best - 1e-6) {
    s.best = val;
    res.best_epoch = epoch;
    s.best_state = cloneState(module);
    s.bad = 0;
    s.lr_bad = 0;
  } else {
    ++s.bad;
    if (++s.lr_bad >= cfg.lr_patience) {
      s.lr *= 0.5;
      setLearningRate(opt, s.lr);
      s.lr_bad = 0;
    }
  }
}

/// Writes the checkpoint after epoch `epoch` atomically: model, best model, optimizer, loop
/// state.
void saveCheckpoint(torch::nn::Module& module, torch::optim::Adam& opt, const LoopState& s,
                    int best_epoch, int epoch, const std::string& path) {
  torch::serialize::OutputArchive a, ma, ba, oa;
  writeState(ma, module);
  {
    const auto current = cloneState(module);
    assignState(module, s.best_state);
    writeState(ba, module);
    assignState(module, current);
  }
  opt.save(oa);
  a.write("model", ma);
  a.write("best", ba);
  a.write("optim", oa);
  nlohmann::json st_json = {{"epoch", epoch}, {"best_val", s.best}, {"best_epoch", best_epoch},
                            {"bad", s.bad},   {"lr_bad", s.lr_bad}, {"lr", s.lr}};
  a.write("loop_state", c10::IValue(st_json.dump()));
  atomicSave(a, path);
}

}  // namespace

TrainLoopResult runTrainLoop(
    torch::nn::Module& module, int64_t n,
    const std::function<torch::Tensor(const torch::Tensor&, torch::Generator&, int)>& batch_loss,
    const std::function<double()>& validate, const TrainLoopConfig& cfg) {
  const auto t_start = std::chrono::steady_clock::now();
  torch::optim::Adam opt(module.parameters(),
                         torch::optim::AdamOptions(cfg.lr).weight_decay(cfg.weight_decay));
  TrainLoopResult res;
  LoopState s;
  s.lr = cfg.lr;
  s.best_state = cloneState(module);
  std::error_code ec;
  if (cfg.resume && !cfg.checkpoint_path.empty() && fs::is_regular_file(cfg.checkpoint_path, ec)) {
    resumeFromCheckpoint(module, opt, cfg, s, res);
  }
  setLearningRate(opt, s.lr);
  const int64_t nb = (n + cfg.batch_size - 1) / cfg.batch_size;
  int epoch = s.start_epoch;
  for (; epoch < cfg.epochs; ++epoch) {
    if (s.bad >= cfg.patience) {
      res.early_stopped = true;
      break;
    }
    torch::manual_seed(cfg.seed * 1000003ull + epoch);
    auto gen = at::make_generator<at::CPUGeneratorImpl>(cfg.seed * 7919ull + epoch);
    const auto perm = torch::randperm(n, gen);
    char label[160];
    std::snprintf(label, sizeof label, "%s epoch %d/%d", cfg.label.c_str(), epoch + 1, cfg.epochs);
    core::ProgressBar bar(label, static_cast<std::size_t>(nb), cfg.progress);
    const double loss_sum =
        trainEpoch(module, opt, perm, n, nb, cfg.batch_size, batch_loss, gen, epoch, bar);
    const double val = validateEpoch(module, validate, cfg.label);
    recordValidation(val, epoch, module, opt, cfg, s, res);
    char st[160];
    std::snprintf(st, sizeof st, "loss %.4f val %.4f best %.4f (epoch %d) lr %.2g",
                  loss_sum / static_cast<double>(nb), val, s.best, res.best_epoch + 1, s.lr);
    bar.finish(st);
    if (!cfg.checkpoint_path.empty()) {
      saveCheckpoint(module, opt, s, res.best_epoch, epoch, cfg.checkpoint_path);
    }
    // The epoch's line comes after its checkpoint is in place: a run killed after the line
    // resumes after this epoch.
    if (!cfg.progress) std::fprintf(stderr, "%s: %s\n", label, st);
  }
  assignState(module, s.best_state);
  module.eval();
  res.epochs_run = epoch;
  res.best_val = s.best;
  res.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
  return res;
}

TrainLoopConfig trainLoopConfigFor(const TrainOptions& o, const std::string& stem) {
  TrainLoopConfig lc;
  lc.seed = o.seed;
  lc.resume = o.resume;
  lc.progress = o.progress;
  lc.checkpoint_path =
      (fs::path(o.models_dir) / "checkpoints" / (stem + "_" + o.split + ".ckpt")).string();
  lc.label = stem + " " + o.split;
  return lc;
}

nlohmann::json trainedModelMetadata(const std::string& model, const TrainOptions& o, double dt_s,
                                    int obs_len, int pred_len, double pos_scale_m,
                                    const nlohmann::json& config, std::size_t train_samples,
                                    std::size_t val_samples, const TrainLoopResult& res) {
  return {{"format_version", kModelFormatVersion},
          {"model", model},
          {"split", o.split},
          {"dt_s", dt_s},
          {"obs_len", obs_len},
          {"pred_len", pred_len},
          {"normalization", {{"pos_scale_m", pos_scale_m}}},
          {"config", config},
          {"seed", o.seed},
          {"command", o.command},
          {"train_samples", train_samples},
          {"val_samples", val_samples},
          {"best_epoch", res.best_epoch + 1},
          {"train_seconds", res.seconds}};
}

TrainReport trainReportFor(const std::string& model_path, const TrainLoopResult& res,
                           const std::string& val_metric) {
  TrainReport rep;
  rep.model_path = model_path;
  rep.epochs_run = res.epochs_run;
  rep.best_epoch = res.best_epoch + 1;
  rep.best_val = res.best_val;
  rep.val_metric = val_metric;
  rep.seconds = res.seconds;
  rep.resumed = res.resumed;
  return rep;
}

}  // namespace covnav::prediction::detail
