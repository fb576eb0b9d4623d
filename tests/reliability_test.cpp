// The torch-free pieces that keep run folders consistent and refuse bad input (issue 15):
// checkpoint file header and checksum, progress.csv repair, the run-folder lock, config text
// quirks (BOM, CRLF, quoted keys), --set hygiene, resume flags, bench table merging and the
// bounded time-space buffer. tests/run_folder_test.sh drives the same through `mtc`.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <string>

#include "env/config.h"
#include "io/config.h"
#include "io/csv_merge.h"
#include "io/run_lock.h"
#include "io/time_space_buffer.h"
#include "rl/checkpoint_file.h"
#include "rl/progress_log.h"
#include "rl/run_flags.h"
#include "rl/train_config.h"

namespace mtc {
namespace {

namespace fs = std::filesystem;

std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

fs::path temp_dir(const std::string& name) {
  const fs::path d = fs::temp_directory_path() / (name + "-" + std::to_string(::getpid()));
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

rl::CheckpointHeader header() {
  rl::CheckpointHeader h;
  h.env = "ring", h.observation = "precise", h.model = "mlp";
  h.shape = "3 inputs, 256-256 tanh, 1 slot(s)", h.shape_digest = "00112233aabbccdd";
  h.config = "env: ring\ntrain:\n  lr: 0.0002\n  iterations: 3\n";
  h.iteration = 4, h.best_iteration = 4, h.best_eval = 3.5, h.weights_digest = "abc";
  return h;
}

TEST(CheckpointFile, RoundTripsItsHeaderAndPayload) {
  const std::string payload = std::string("PK\x03\x04", 4) + std::string(1000, '\x7f');
  const rl::CheckpointFile f = rl::decode_checkpoint(rl::encode_checkpoint(header(), payload), "c");
  EXPECT_FALSE(f.legacy);
  EXPECT_EQ(f.payload, payload);
  EXPECT_EQ(f.header.iteration, 4);
  EXPECT_DOUBLE_EQ(f.header.best_eval, 3.5);
  EXPECT_EQ(f.header.config, header().config);
  rl::CheckpointHeader none = header();
  none.best_eval = -INFINITY, none.best_iteration = 0;  // no evaluation yet: JSON null
  EXPECT_EQ(rl::decode_checkpoint(rl::encode_checkpoint(none, payload), "c").header.best_eval,
            -INFINITY);
}

TEST(CheckpointFile, AnyFlippedOrMissingByteIsFound) {
  const std::string bytes = rl::encode_checkpoint(header(), std::string(300, 'w'));
  for (size_t i = 0; i < bytes.size(); i += 7) {
    std::string bad = bytes;
    bad[i] = static_cast<char>(bad[i] ^ 0x10);
    EXPECT_NE(error_of([&] { rl::decode_checkpoint(bad, "ck.pt"); }), "") << "byte " << i;
  }
  const std::string cut = error_of([&] { rl::decode_checkpoint(bytes.substr(0, 250), "ck.pt"); });
  EXPECT_NE(cut.find("checkpoint 'ck.pt' is damaged"), std::string::npos) << cut;
  EXPECT_NE(error_of([&] { rl::decode_checkpoint("hello", "x"); }).find("not an mtc checkpoint"),
            std::string::npos);
  // A bare libtorch archive (written before format 2) still loads, unchecked.
  EXPECT_TRUE(rl::decode_checkpoint(std::string("PK\x03\x04zz", 6), "old").legacy);
}

// Found by tests/fuzz/checkpoint_fuzz.cpp: a header whose checksum matches (so it was written
// so, or forged) can still hold values a resume cannot use. Each is one line naming the file.
TEST(CheckpointFile, HeaderValuesAreCheckedNotConverted) {
  const std::string good = rl::encode_checkpoint(header(), "PK\x03\x04w");
  // Rewrites one header field's JSON text and reseals the checksum, as a forger would.
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string head = good.substr(0, good.find("\nfnv1a64 ") + 1);
    const size_t at = head.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    head.replace(at, from.size(), to);
    const std::string payload = good.substr(good.find('\n', head.size()) + 1);
    return head + "fnv1a64 " + rl::fnv1a64_hex(head + payload) + "\n" + payload;
  };
  ASSERT_EQ(
      error_of([&] { rl::decode_checkpoint(with("\"iteration\":4", "\"iteration\":4"), "c"); }),
      "");
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{
           {"\"iteration\":4", "\"iteration\":1e300"},  // was undefined behaviour (UBSan)
           {"\"iteration\":4", "\"iteration\":-5"},
           {"\"iteration\":4", "\"iteration\":4.5"},
           {"\"best_iteration\":4", "\"best_iteration\":18446744073709551615"},
           {"\"best_eval\":3.5", "\"best_eval\":\"x\""}}) {
    const std::string e = error_of([&] { rl::decode_checkpoint(with(from, to), "ck.pt"); });
    EXPECT_NE(e.find("checkpoint 'ck.pt' is damaged (header: "), std::string::npos) << to << e;
    EXPECT_EQ(e.find('\n'), std::string::npos) << e;
  }
  // A run config that is not YAML was a parser error naming no file, thrown at the run check.
  const std::string e = error_of([&] {
    rl::decode_checkpoint(with("\"config\":\"env: ring", "\"config\":\"env: [ring"), "ck.pt");
  });
  EXPECT_NE(e.find("checkpoint 'ck.pt' is damaged (header: run config:"), std::string::npos) << e;
}

TEST(CheckpointFile, MismatchNamesWhatDiffers) {
  const rl::CheckpointHeader run = header();
  EXPECT_EQ(rl::checkpoint_mismatch(run, run, "c"), "");
  rl::CheckpointHeader other = run;
  other.env = "merge", other.observation = "image";
  EXPECT_NE(rl::checkpoint_mismatch(other, run, "c").find("is for merge with image observations"),
            std::string::npos);
  other = run;
  other.shape_digest = "ffff";
  other.shape = "3 inputs, 64-64 tanh, 1 slot(s)";
  EXPECT_NE(rl::checkpoint_mismatch(other, run, "c").find("64-64"), std::string::npos);
  other = run;
  other.config = "env: ring\ntrain:\n  lr: 0.0001\n  iterations: 3\n";
  EXPECT_NE(rl::checkpoint_mismatch(other, run, "c").find("train.lr: 0.0001"), std::string::npos);
  other.config = "env: ring\ntrain:\n  lr: 0.0002\n  iterations: 50\n";  // may be raised
  EXPECT_EQ(rl::checkpoint_mismatch(other, run, "c"), "");
}

std::string row(int it) {
  rl::IterationLog l;
  l.iteration = it;
  return rl::progress_csv_row(l);
}

TEST(ProgressLog, KeepsOnlyTheRowsOfCompletedIterationsInOrder) {
  const std::string h = rl::progress_csv_header();
  const rl::KeptProgress ok = rl::keep_progress_rows(h + row(1) + row(2) + row(3), 2);
  EXPECT_EQ(ok.text, h + row(1) + row(2));
  EXPECT_EQ(ok.dropped, 1);  // iteration 3's checkpoint never landed
  const std::string junk = h + row(1) + "garbage\n" + row(2) + row(2) + "7,1,2\n" + row(3);
  const rl::KeptProgress k = rl::keep_progress_rows(junk, 3);
  EXPECT_EQ(k.text, h + row(1) + row(2) + row(3));
  EXPECT_EQ(k.dropped, 3);
  const std::string half = row(2).substr(0, 10);  // a write cut short: no newline
  EXPECT_EQ(rl::keep_progress_rows(h + row(1) + half, 2).text, h + row(1));
  EXPECT_EQ(rl::keep_progress_rows("", 5).text, h);
}

TEST(RunLock, ASecondWriterIsRefusedWithTheHoldersPid) {
  const fs::path d = temp_dir("mtc-lock");
  {
    io::RunLock first(d.string());
    const std::string e = error_of([&] { io::RunLock second(d.string()); });
    EXPECT_NE(e.find("in use by another mtc process (pid " + std::to_string(::getpid()) + ")"),
              std::string::npos)
        << e;
  }
  EXPECT_FALSE(fs::exists(d / "train.pid"));  // released and cleaned up
  EXPECT_EQ(error_of([&] { io::RunLock again(d.string()); }), "");
  fs::remove_all(d);
}

TEST(ConfigText, ByteOrderMarkCrlfAndQuotedKeysLoad) {
  const fs::path d = temp_dir("mtc-cfgtext");
  const std::string body = "env: ring\nsim:\n  horizon_steps: 123\n";
  std::string crlf;
  for (const char c : body) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
  const std::vector<std::string> texts = {"\xEF\xBB\xBF" + body, crlf,
                                          "\"env\": \"ring\"\nsim:\n  horizon_steps: 123\n",
                                          "sim:\n  horizon_steps: 123\nenv: ring\n"};
  for (size_t i = 0; i < texts.size(); ++i) {
    const std::string p = (d / ("c" + std::to_string(i) + ".yaml")).string();
    std::ofstream(p, std::ios::binary) << texts[i];
    EXPECT_EQ(error_of([&] { EXPECT_EQ(env::load_config(p, "ring").horizon_steps, 123); }), "")
        << i;
  }
  fs::remove_all(d);
}

TEST(ConfigText, SetRefusesControlCharactersAndOddKeys) {
  env::EnvConfig c = env::default_config("merge");
  const double inflow = c.inflow_vph;
  const std::string e =
      error_of([&] { env::apply_overrides(c, {"sim.dt_s=0.1\nnetwork:\n  inflow_vph: 0"}); });
  EXPECT_NE(e.find("control character"), std::string::npos) << e;
  EXPECT_EQ(e.find('\n'), std::string::npos);
  EXPECT_DOUBLE_EQ(c.inflow_vph, inflow);
  EXPECT_NE(error_of([&] { env::apply_overrides(c, {"sim.dt_s: 1=2"}); }).find("dotted words"),
            std::string::npos);
  // Found by tests/fuzz/config_fuzz.cpp: refusals that quoted the argument before the
  // control-character check printed its newlines (a --set without '=', a train.profile= that
  // contradicts --profile).
  rl::RunFlags ring;
  ring.env = "ring";
  const rl::RunConfig stored = rl::new_run_config(ring);
  rl::RunFlags f = ring;
  f.profile = "paper";
  for (const std::string& kv :
       {std::string("sim.dt_s\nnetwork: x"), std::string("train.profile=x\ny")}) {
    f.set = {kv};
    const std::string m = error_of([&] { rl::new_run_config(f); });
    EXPECT_NE(m.find("control character"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
    EXPECT_NE(error_of([&] { rl::resumed_run_config(stored, f); }).find("control character"),
              std::string::npos);
  }
}

// The libFuzzer target (tests/fuzz/config_fuzz.cpp) in a bounded, seeded form that needs no
// clang and runs in every build (the debug preset's ASan + UBSan included): a thousand mutated
// config files must each load or be refused with a ConfigError or std::invalid_argument naming
// the file, never crash or throw anything else.
TEST(ConfigText, MutatedConfigsLoadOrFailCleanly) {
  std::ifstream in(std::string(MTC_SOURCE_DIR) + "/configs/recipes/ring-image.yaml");
  const std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  ASSERT_FALSE(good.empty());
  const fs::path d = temp_dir("mtc-mutate");
  const std::string path = (d / "m.yaml").string();
  const std::string alphabet = ":-[]{}#'\"\n\r\t 0123456789.eE,&*!|>%@`\xEF\xBB\xBF\x00";
  uint64_t x = 12345;
  const auto next = [&x] {
    return (x = x * 6364136223846793005ull + 1442695040888963407ull) >> 33;
  };
  int loaded = 0;
  for (int k = 0; k < 1000; ++k) {
    std::string m = good;
    for (int e = 0, n = 1 + static_cast<int>(next() % 4); e < n; ++e) {
      const size_t at = next() % m.size();
      const char c = alphabet[next() % alphabet.size()];
      switch (next() % 3) {
        case 0:
          m[at] = c;
          break;
        case 1:
          m.insert(at, 1, c);
          break;
        default:
          m.erase(at, 1 + next() % 8);
      }
    }
    std::ofstream(path, std::ios::binary) << m;
    try {
      rl::load_run_config(path);
      ++loaded;
    } catch (const io::ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    } catch (const std::invalid_argument&) {
    }  // anything else escapes and fails the test
  }
  EXPECT_GT(loaded, 0);
  fs::remove_all(d);
}

TEST(RunFlags, SetThatContradictsAFlagIsRefused) {
  rl::RunFlags f;
  f.env = "ring", f.obs = "precise", f.seed = 3;
  f.set = {"train.seed=4"};
  EXPECT_NE(
      error_of([&] { rl::new_run_config(f); }).find("--set train.seed=4 contradicts --seed 3"),
      std::string::npos);
  f.set = {"train.profile=fast"};
  const rl::RunConfig c = rl::new_run_config(f);
  EXPECT_EQ(c.train.profile, "fast");
  EXPECT_DOUBLE_EQ(c.train.lr, 2e-4);  // the profile's values, not only its name
  f.profile = "paper";
  EXPECT_NE(error_of([&] { rl::new_run_config(f); }).find("contradicts --profile paper"),
            std::string::npos);
}

// --profile goes beneath --config: a recipe's own keys win over the profile's values (as
// `mtc reproduce` applies recipes after the profile), the profile fills the keys it leaves.
TEST(RunFlags, ConfigFileKeysWinOverTheProfile) {
  rl::RunFlags f;
  f.env = "figure_eight", f.obs = "precise", f.profile = "fast";
  f.config = std::string(MTC_SOURCE_DIR) + "/configs/recipes/figure_eight-precise.yaml";
  const rl::RunConfig c = rl::new_run_config(f);
  EXPECT_EQ(c.train.profile, "fast");
  EXPECT_EQ(c.train.episodes_per_batch, 30);  // the recipe's (fast: 6)
  EXPECT_DOUBLE_EQ(c.train.lr, 5e-5);         // the recipe's (fast: 2e-4)
  EXPECT_EQ(c.train.sgd_iters, 5);            // the profile's: the recipe names none
  EXPECT_EQ(c.train.minibatch, 512);
  f.set = {"train.episodes_per_batch=12"};  // --set still wins over both
  EXPECT_EQ(rl::new_run_config(f).train.episodes_per_batch, 12);
}

TEST(RunFlags, ResumeRefusesContradictionsAndAppliesIterations) {
  rl::RunFlags make;
  make.env = "ring", make.obs = "precise", make.profile = "fast", make.seed = 2;
  const rl::RunConfig stored = rl::new_run_config(make);
  rl::RunFlags f;
  f.env = "ring";
  f.iterations = 7;
  EXPECT_EQ(rl::resumed_run_config(stored, f).train.iterations, 7);
  f = make;  // repeating what the run is: fine
  EXPECT_EQ(rl::resumed_run_config(stored, f).train.seed, 2);
  const auto refused = [&](rl::RunFlags g, const std::string& what) {
    const std::string e = error_of([&] { rl::resumed_run_config(stored, g); });
    EXPECT_NE(e.find(what), std::string::npos) << e;
  };
  rl::RunFlags g;
  g.env = "merge";
  refused(g, "this run trains ring, not merge");
  g.env = "ring", g.obs = "image";
  refused(g, "--obs image contradicts the run: observation.kind is precise in the run");
  g.obs = "", g.seed = 5;
  refused(g, "--seed 5 contradicts the run");
  g.seed.reset(), g.profile = "paper";
  refused(g, "--profile paper contradicts the run");
  g.profile = "", g.set = {"train.lr=1"};
  refused(g, "--set train.lr=1 contradicts the run: train.lr is 0.0002 in the run, 1 asked");
  // A run made with --config and other flags resumes with the same command line; the file
  // alone (image observations, no profile) is not what the run was made with.
  const fs::path file = fs::temp_directory_path() / ("mtc_resume_cfg_" + std::to_string(getpid()));
  std::ofstream(file) << "env: ring\nreward:\n  speed_weight: 0.5\n";
  rl::RunFlags with_file = make;
  with_file.config = file.string();
  const rl::RunConfig from_file = rl::new_run_config(with_file);
  with_file.iterations = 9;
  EXPECT_EQ(rl::resumed_run_config(from_file, with_file).train.iterations, 9);
  std::ofstream(file) << "env: ring\nreward:\n  speed_weight: 0.7\n";  // the file edited since
  const std::string e = error_of([&] { rl::resumed_run_config(from_file, with_file); });
  EXPECT_NE(e.find("reward.speed_weight is 0.5 in the run, 0.7 asked"), std::string::npos) << e;
  fs::remove(file);
}

TEST(CsvMerge, AFilteredRunReplacesOnlyItsRows) {
  const std::string old = "case,v\na,1\nb,2\nc,3\n";
  EXPECT_EQ(io::merge_csv_rows(old, "case,v\nb,20\nd,4\n"), "case,v\na,1\nb,20\nc,3\nd,4\n");
  EXPECT_EQ(io::merge_csv_rows(old, "case,v\n"), old);  // nothing measured: nothing lost
  EXPECT_EQ(io::merge_csv_rows(old, "case,w\nb,1\n"), "case,w\nb,1\n");  // new format
}

TEST(TimeSpaceBuffer, StaysBoundedAndCoversTheWholeEpisode) {
  io::TimeSpaceBuffer b(1000);
  int64_t last = -1;
  for (int64_t k = 0; k < 1000000; ++k) {
    if (!b.wants(k)) continue;
    for (int v = 0; v < 10; ++v) b.add(k, {static_cast<float>(k), 0.0f, 0.0f, v, false});
    last = k;
  }
  EXPECT_LT(b.samples().size(), 1000u);
  EXPECT_GT(b.samples().size(), 400u);
  EXPECT_FLOAT_EQ(b.samples().front().time_s, 0.0f);
  EXPECT_GT(b.samples().back().time_s, 0.9e6f);  // still reaches the end
  EXPECT_GE(last, 999000);
  for (size_t i = 0; i < b.samples().size(); i += 10) {  // whole steps, never half of one
    EXPECT_EQ(b.samples()[i].vehicle, 0);
    EXPECT_EQ(static_cast<int64_t>(b.samples()[i].time_s) % b.stride(), 0);
  }
}

}  // namespace
}  // namespace mtc
