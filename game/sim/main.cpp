// skitter-sim: headless runs of the Skitter simulation (dynamics responses, spider walks).

#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "cli_args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "skitter/anim/creature_file.hpp"

namespace {
constexpr const char* kUsage =
    "usage: skitter-sim response --f F --zeta Z --r R --dt T --duration D --input "
    "step|ramp-stop|sine\n"
    "                            [--method seed|exact] [--svg FILE]\n"
    "       skitter-sim walk [--legs 4|6|8 | --creature FILE] --terrain flat|hills|steps|world\n"
    "                        --path line|square|circle|demo --seconds S --hz H --seed K --json\n"
    "                        [--trace FILE.csv]\n"
    "       (world is the game's ground, demo the game's course steered by its autopilot)\n"
    "       skitter-sim crowd --count N [--legs 4|6|8 | --creature FILE] --seconds S --hz H\n"
    "                         [--threads T] [--terrain hills|world] [--seed K] --json\n";
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << kUsage;
    return skitter::game::kExitUsage;
  }
  const std::string command = argv[1];
  const std::vector<std::string> args(argv + 2, argv + argc);
  try {
    if (command == "response") return skitter::sim::run_response(args, std::cout);
    if (command == "walk") return skitter::sim::run_walk(args, std::cout);
    if (command == "crowd") return skitter::sim::run_crowd(args, std::cout);
    if (command == "--help" || command == "-h") {
      std::cout << kUsage;
      return 0;
    }
    std::cerr << "skitter-sim: unknown command '" << command << "'\n" << kUsage;
    return 2;
  } catch (const skitter::sim::CliError& e) {
    std::cerr << "skitter-sim " << command << ": " << e.what() << "\n";
    return skitter::game::kExitUsage;
  } catch (const skitter::anim::CreatureFileError& e) {
    std::cerr << "skitter-sim " << command << ": " << e.what() << "\n";
    return skitter::game::kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "skitter-sim " << command << ": error: " << e.what() << "\n";
    return skitter::game::kExitFailure;
  }
}
