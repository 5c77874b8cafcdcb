#include "bridge/test_support.hpp"

#include <fstream>
#include <sstream>

namespace bi::test {

std::string examplePath(const std::string& name) {
  return std::string(BI_SOURCE_DIR) + "/examples/" + name;
}

bridge::LoadedBridge loadExample(const std::string& name) {
  return bridge::loadBridge(examplePath(name));
}

std::string readExampleText(const std::string& name) {
  std::ifstream in(examplePath(name), std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::string smallModelText() {
  return "supports:\n"
         "  - {x_m: 0, width_m: 2, depth_m: 5, ground_z_m: 0}\n"
         "  - {x_m: 40, width_m: 2, depth_m: 5, ground_z_m: 0}\n"
         "  - {x_m: 80, width_m: 2, depth_m: 5, ground_z_m: 0}\n"
         "girder: {depth_m: 3, bottom_width_m: 5}\n"
         "profile: {start_z_m: 15}\n";
}

}  // namespace bi::test
