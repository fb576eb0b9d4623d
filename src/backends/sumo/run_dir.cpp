#include "backends/sumo/run_dir.h"

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "sim/fnv.h"

namespace mtc::sumo {
namespace fs = std::filesystem;
namespace {

uint64_t fnv1a(const std::string& s, uint64_t h = sim::kFnvOffsetBasis) {
  return sim::fnv1a(s.data(), s.size(), h);
}

std::string quoted(const std::string& p) {
  std::string q = "'";
  for (char c : p) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

}  // namespace

void ensure_sumo_home() {
  if (std::getenv("SUMO_HOME")) return;
#ifdef MTC_SUMO_HOME
  setenv("SUMO_HOME", MTC_SUMO_HOME, 0);
#else
  setenv("SUMO_HOME", "/usr/share/sumo", 0);
#endif
}

RunDir::RunDir(std::string dir, bool keep) {
  if (dir.empty()) {
    std::string tmpl = (fs::temp_directory_path() / "mtc-sumo-XXXXXX").string();
    if (!mkdtemp(tmpl.data())) throw std::runtime_error("cannot create a temporary SUMO folder");
    dir_ = tmpl;
    remove_ = !keep;
  } else {
    fs::create_directories(dir);
    dir_ = dir;
  }
}

RunDir::~RunDir() {
  if (!remove_) return;
  std::error_code ec;
  fs::remove_all(dir_, ec);  // best effort: a leftover temp folder is harmless
}

std::string RunDir::write(const std::string& name, const std::string& xml) const {
  const std::string p = (fs::path(dir_) / name).string();
  std::ofstream f(p, std::ios::binary);
  f << xml;
  if (!f) throw std::runtime_error("cannot write " + p);
  return p;
}

std::string RunDir::build_network(const NetworkExport& net) {
  const uint64_t h = fnv1a(net.connections_xml, fnv1a(net.edges_xml, fnv1a(net.nodes_xml)));
  char tag[32];
  std::snprintf(tag, sizeof(tag), "%016llx", static_cast<unsigned long long>(h));
  const std::string stem = std::string("net_") + tag;
  const std::string net_path = (fs::path(dir_) / (stem + ".net.xml")).string();
  if (fs::exists(net_path)) return net_path;
  const std::string nod = write(stem + ".nod.xml", net.nodes_xml);
  const std::string edg = write(stem + ".edg.xml", net.edges_xml);
  const std::string con = write(stem + ".con.xml", net.connections_xml);
  const std::string log = (fs::path(dir_) / (stem + ".netconvert.log")).string();
  const std::string tmp = net_path + ".tmp.xml";
  ensure_sumo_home();
  // FLOW's netconvert settings: internal links on, no turnarounds; mtc's coordinates kept.
  const std::string cmd = std::string(MTC_NETCONVERT) + " --node-files " + quoted(nod) +
                          " --edge-files " + quoted(edg) + " --connection-files " + quoted(con) +
                          " --output-file " + quoted(tmp) +
                          " --no-internal-links false --no-turnarounds true"
                          " --offset.disable-normalization true > " +
                          quoted(log) + " 2>&1";
  if (std::system(cmd.c_str()) != 0 || !fs::exists(tmp)) {
    std::ifstream f(log);
    std::stringstream ss;
    ss << f.rdbuf();
    throw std::runtime_error("netconvert failed for " + nod + ":\n" + ss.str());
  }
  fs::rename(tmp, net_path);
  return net_path;
}

}  // namespace mtc::sumo
