// skitter-spider-gen: writes the rigged spider mesh as binary glTF.
//   skitter-spider-gen [--legs 4|6|8] --out FILE.glb

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>
#include <string>

#include "spider_gltf.hpp"

namespace {

int usage(const char* message) {
  std::fprintf(stderr,
               "skitter-spider-gen: %s\nusage: skitter-spider-gen [--legs 4|6|8] --out FILE.glb\n",
               message);
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  int legs = 4;
  std::string out;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      std::printf("usage: skitter-spider-gen [--legs 4|6|8] --out FILE.glb\n");
      return 0;
    }
    if (i + 1 >= argc) return usage(("missing value after " + arg).c_str());
    const std::string value = argv[++i];
    if (arg == "--legs") {
      if (value != "4" && value != "6" && value != "8") {
        return usage(("--legs must be 4, 6 or 8 (got '" + value + "')").c_str());
      }
      legs = std::atoi(value.c_str());
    } else if (arg == "--out") {
      out = value;
    } else {
      return usage(("unknown option " + arg).c_str());
    }
  }
  if (out.empty()) return usage("--out FILE.glb is required");
  try {
    const auto bytes = skitter::spider_asset::generate_spider_glb(legs);
    std::ofstream file(out, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    file.close();
    if (!file) {
      std::fprintf(stderr, "skitter-spider-gen: cannot write %s\n", out.c_str());
      return 1;
    }
    std::printf("skitter-spider-gen: wrote %s (%d legs, %zu bytes)\n", out.c_str(), legs,
                bytes.size());
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skitter-spider-gen: %s\n", e.what());
    return 1;
  }
  return 0;
}
