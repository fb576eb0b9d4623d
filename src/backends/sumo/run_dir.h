#pragma once
// The folder a SUMO engine writes its inputs to, and the netconvert call.
//
// Networks are cached by content: the ring and figure eight get a new network per episode
// (length / radius), the open networks the same one every time, which then costs nothing.
#include <string>

#include "backends/sumo/network_export.h"

namespace mtc::sumo {

class RunDir {
 public:
  // dir empty: a fresh folder under the system temp dir, removed again by the destructor
  // unless keep is set. A given dir is created if needed and never removed.
  explicit RunDir(std::string dir = "", bool keep = false);
  ~RunDir();
  RunDir(const RunDir&) = delete;
  RunDir& operator=(const RunDir&) = delete;

  const std::string& path() const { return dir_; }
  // Writes the plain XML files and runs netconvert unless this exact network was built
  // already; returns the .net.xml path. Throws std::runtime_error with netconvert's output
  // when it fails.
  std::string build_network(const NetworkExport& net);
  // Writes `xml` to <dir>/<name> and returns the path.
  std::string write(const std::string& name, const std::string& xml) const;

 private:
  std::string dir_;
  bool remove_ = false;
};

// Sets SUMO_HOME to the installed data folder if it is unset (libsumo and netconvert warn
// or fail to validate without it).
void ensure_sumo_home();

}  // namespace mtc::sumo
