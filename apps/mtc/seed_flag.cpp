#include "seed_flag.h"

#include <string>

namespace mtc::app {

const CLI::Validator& seed_range() {
  static const CLI::Validator v(
      [](std::string& s) -> std::string {
        const std::string max = "9223372036854775807";
        const bool digits = !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
        const std::string t =
            digits ? s.substr(std::min(s.find_first_not_of('0'), s.size() - 1)) : s;
        if (!digits || t.size() > max.size() || (t.size() == max.size() && t > max)) {
          return "a seed is an integer from 0 to " + max + ", not '" + s + "'";
        }
        return "";
      },
      "SEED");
  return v;
}

}  // namespace mtc::app
