// skitter-spider-gen: writes the rigged spider mesh as binary glTF.
//   skitter-spider-gen [--legs 4|6|8] --out FILE.glb

#include <cstdio>
#include <exception>
#include <string>

#include "skitter/cli/args.hpp"
#include "skitter/cli/exit_codes.hpp"
#include "skitter/cli/tool.hpp"
#include "skitter/core/atomic_file.hpp"
#include "spider_gltf.hpp"

namespace {

using namespace skitter;

constexpr const char* kUsage = "usage: skitter-spider-gen [--legs 4|6|8] --out FILE.glb [--help]\n";

int run(int argc, char** argv) {
  int legs = 4;
  std::string out;
  try {
    const cli::Args args(std::vector<std::string>(argv + 1, argv + argc), {"legs", "out"}, {});
    if (args.help()) {
      std::fputs(kUsage, stdout);
      return cli::kExitOk;
    }
    legs = static_cast<int>(args.integer("legs", 4, 4, 8));
    if (legs % 2 != 0) throw cli::UsageError("--legs must be 4, 6 or 8");
    out = args.required_text("out");
  } catch (const cli::UsageError& e) {
    std::fprintf(stderr, "skitter-spider-gen: %s\n%s", e.what(), kUsage);
    return cli::kExitUsage;
  }
  try {
    const auto bytes = spider_asset::generate_spider_glb(legs);
    core::write_file_atomically(out, bytes);
    std::printf("skitter-spider-gen: wrote %s (%d legs, %zu bytes)\n", out.c_str(), legs,
                bytes.size());
  } catch (const core::WriteError& e) {
    std::fprintf(stderr, "skitter-spider-gen: %s\n", e.what());
    return cli::kExitWriteFailed;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "skitter-spider-gen: %s\n", e.what());
    return cli::kExitFailure;
  }
  return cli::kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  cli::start_tool();
  const int code = run(argc, argv);
  return cli::finish_stdout("skitter-spider-gen", code);
}
