#include "experiment/config_dump.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "experiment/config_schema.hpp"
#include "experiment/scene_source.hpp"

namespace limbmpc::experiment {

// The keys, their order and when each is written: experiment/config_schema.cpp.
std::string dump_config(const Config& config) {
  std::ostringstream s;
  write_config_keys(s, config, /*derived=*/true);
  return s.str();
}
std::string dump_base_config(const Config& config) {
  std::ostringstream s;
  write_config_keys(s, config, /*derived=*/false);
  return s.str();
}

std::string file_digest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot read");
  std::stringstream bytes;
  bytes << in.rdbuf();
  return hash_text(bytes.str());
}

std::string config_identity(const Config& config) {
  Config named = config;
  named.scene.model = "digest:" + scene_source(config).digest;
  return dump_config(named);
}

std::string hash_text(const std::string& text) {
  std::uint64_t h = 1469598103934665603ull;
  for (const unsigned char ch : text) {
    h ^= ch;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

}  // namespace limbmpc::experiment
