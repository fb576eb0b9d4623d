#include "io/machine.h"

#include <cctype>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <thread>

#include "build_revision.h"  // generated: MTC_BUILD_REVISION (cmake/build_revision.cmake)

namespace mtc::io {

std::string machine_name() {
  std::string model = "unknown-cpu";
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) model = line.substr(colon + 1);
      break;
    }
  }
  std::string slug;
  for (char c : model) {
    const auto u = static_cast<unsigned char>(c);
    if (std::isalnum(u)) {
      slug += static_cast<char>(std::tolower(u));
    } else if (!slug.empty() && slug.back() != '-') {
      slug += '-';
    }
  }
  while (!slug.empty() && slug.back() == '-') slug.pop_back();
  return slug + "-" + std::to_string(std::thread::hardware_concurrency()) + "cpu";
}

std::string git_revision() { return MTC_BUILD_REVISION; }

std::string utc_timestamp() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

}  // namespace mtc::io
