// libFuzzer target: a run config as `mtc train --config FILE --set K=V ...` reads it
// (rl::new_run_config: the file, its profile, then each --set, then the whole-config checks).
//
// Input: the config file's bytes, then optionally NUL-separated --set arguments
// ("env: ring\n...\0train.lr=1e-4\0sim.dt_s=0.2"), so both the file and the overrides are
// mutated. What must hold for every input:
//  - it loads, or is refused with io::ConfigError / std::invalid_argument: one line, and a
//    ConfigError names its source (the file or the --set); nothing else escapes;
//  - a config that loads saves (to_yaml, as config.yaml in a run folder) to a file that loads
//    back to the same config, and resumes against itself without a complaint.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "io/config.h"
#include "rl/run_flags.h"
#include "rl/train_config.h"

namespace {

namespace fs = std::filesystem;

// One folder per fuzzing process (fork / -jobs runs do not collide), removed at exit.
const fs::path& work_dir() {
  static const fs::path dir = [] {
    std::string tmpl = (fs::temp_directory_path() / "mtc-config-fuzz-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) std::abort();
    std::atexit([] { fs::remove_all(work_dir()); });
    return fs::path(tmpl);
  }();
  return dir;
}

void write_file(const fs::path& p, const std::string& bytes) {
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  if (!out) std::abort();
}

[[noreturn]] void fail(const char* what, const std::string& detail) {
  std::fprintf(stderr, "config_fuzz: %s\n%s\n", what, detail.c_str());
  std::abort();
}

// A refusal is one line (main prints the first line only, so a second one would be lost).
void check_message(const std::string& msg, bool must_name, const std::string& path) {
  if (msg.empty() || msg.find('\n') != std::string::npos) fail("refusal is not one line", msg);
  if (must_name && msg.find(path) == std::string::npos && msg.find("--set") == std::string::npos) {
    fail("ConfigError names neither the file nor the --set", msg);
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  for (size_t start = 0;;) {
    const size_t nul = input.find('\0', start);
    parts.push_back(input.substr(start, nul == std::string::npos ? nul : nul - start));
    if (nul == std::string::npos) break;
    start = nul + 1;
  }
  if (parts.size() > 5) return -1;  // a few --set are enough; keeps inputs focused

  const std::string path = (work_dir() / "config.yaml").string();
  write_file(path, parts[0]);
  mtc::rl::RunFlags flags;
  flags.config = path;
  flags.set.assign(parts.begin() + 1, parts.end());

  mtc::rl::RunConfig cfg;
  try {
    cfg = mtc::rl::new_run_config(flags);
  } catch (const mtc::io::ConfigError& e) {
    check_message(e.what(), true, path);
    return 0;
  } catch (const std::invalid_argument& e) {
    check_message(e.what(), false, path);
    return 0;
  }  // anything else escapes: libFuzzer reports the uncaught exception and keeps the input

  // config.yaml of a run folder: must load back to the same config, and resume against
  // itself (a resume with no flags changes nothing).
  const std::string saved = mtc::rl::to_yaml(cfg);
  const std::string saved_path = (work_dir() / "saved.yaml").string();
  write_file(saved_path, saved);
  mtc::rl::RunConfig again;
  try {
    again = mtc::rl::load_run_config(saved_path);
  } catch (const std::exception& e) {
    fail("a loaded config's to_yaml does not load back", saved + "\n" + e.what());
  }
  if (mtc::rl::to_yaml(again) != saved) {
    fail("a loaded config's to_yaml loads back differently",
         saved + "\n---\n" + mtc::rl::to_yaml(again));
  }
  mtc::rl::RunFlags none;
  none.env = cfg.env.env;
  try {
    if (mtc::rl::to_yaml(mtc::rl::resumed_run_config(again, none)) != saved) {
      fail("resume without flags changed the config", saved);
    }
  } catch (const std::exception& e) {
    fail("resume without flags was refused", saved + "\n" + e.what());
  }
  return 0;
}
