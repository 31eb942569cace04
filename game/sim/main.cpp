// skitter-sim: headless runs of the Skitter simulation (dynamics responses, spider walks).

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "skitter/anim/creature_file.hpp"
#include "skitter/assets/gltf_loader.hpp"
#include "skitter/cli/args.hpp"
#include "skitter/cli/exit_codes.hpp"
#include "skitter/cli/tool.hpp"
#include "skitter/core/atomic_file.hpp"
#include "skitter/core/quote.hpp"
#include "skitter/rig/rig_bind_error.hpp"

namespace {

int run(int argc, char** argv) {
  using namespace skitter;
  if (argc < 2) {
    std::cerr << sim::kUsage;
    return cli::kExitUsage;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "response") return sim::run_response(args, std::cout);
    if (command == "walk") return sim::run_walk(args, std::cout);
    if (command == "crowd") return sim::run_crowd(args, std::cout);
    if (command == "--help" || command == "-h") {
      std::cout << sim::kUsage;
      return cli::kExitOk;
    }
    std::cerr << "skitter-sim: unknown command " << core::quoted_excerpt(command) << "\n"
              << sim::kUsage;
    return cli::kExitUsage;
  } catch (const cli::UsageError& e) {
    std::cerr << "skitter-sim " << command << ": " << e.what() << "\n";
    return cli::kExitUsage;
  } catch (const anim::CreatureFileError& e) {
    std::cerr << "skitter-sim " << command << ": " << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const rig::RigBindError& e) {
    std::cerr << "skitter-sim " << command << ": " << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const assets::LoadError& e) {
    std::cerr << "skitter-sim " << command << ": " << e.what() << "\n";
    return cli::kExitBadInput;
  } catch (const core::WriteError& e) {
    std::cerr << "skitter-sim " << command << ": " << e.what() << "\n";
    return cli::kExitWriteFailed;
  } catch (const std::exception& e) {
    std::cerr << "skitter-sim " << command << ": error: " << e.what() << "\n";
    return cli::kExitFailure;
  }
}

}  // namespace

int main(int argc, char** argv) {
  skitter::cli::start_tool();
  const int code = run(argc, argv);
  return skitter::cli::finish_stdout("skitter-sim", code);
}
