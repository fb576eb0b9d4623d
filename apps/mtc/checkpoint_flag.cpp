#include "checkpoint_flag.h"

#include <regex>
#include <string>

namespace mtc::app {

void add_checkpoint_flag(CLI::App* cmd, std::string& checkpoint) {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        static const std::regex kept(R"(checkpoints/it[0-9]{4,}\.pt)");
        if (s == "checkpoint.pt" || s == "best.pt" || std::regex_match(s, kept)) return "";
        return "'" + s + "' is not checkpoint.pt, best.pt or checkpoints/it<NNNN>.pt";
      },
      "FILE");
  cmd->add_option("--checkpoint", checkpoint,
                  "checkpoint.pt (the last iteration), best.pt (best deterministic evaluation "
                  "during training) or checkpoints/it<NNNN>.pt (kept with "
                  "train.keep_eval_checkpoints)")
      ->check(v);
}

}  // namespace mtc::app
