#include "engine_flag.h"

#include <stdexcept>

#ifdef MTC_HAVE_SUMO
#include "backends/sumo/sumo_engine.h"
#endif

namespace mtc::app {

CLI::Option* add_engine_flag(CLI::App* cmd, std::string& engine) {
  return cmd
      ->add_option("--engine", engine,
                   "Simulator: native (mtc's engine) or sumo (SUMO through libsumo)")
      ->check(CLI::IsMember({"native", "sumo"}));
}

bool sumo_built() {
#ifdef MTC_HAVE_SUMO
  return true;
#else
  return false;
#endif
}

std::unique_ptr<env::Engine> make_engine(const std::string& name, const std::string& sumo_dir) {
  if (name == "native") return env::make_native_engine();
#ifdef MTC_HAVE_SUMO
  sumo::SumoOptions o;
  o.run_dir = sumo_dir;
  return std::make_unique<sumo::SumoEngine>(o);
#else
  (void)sumo_dir;
  throw std::invalid_argument(
      "this mtc was built without the SUMO backend (install the Debian package 'sumo' and "
      "re-run cmake)");
#endif
}

}  // namespace mtc::app
