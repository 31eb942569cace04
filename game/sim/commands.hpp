#pragma once
// The skitter-sim subcommands. Each takes the arguments after its name, writes its result to out
// (its usage, for --help), and returns the process exit code; bad arguments throw
// cli::UsageError, a failed write core::WriteError.

#include <ostream>
#include <string>
#include <vector>

namespace skitter::sim {

inline constexpr const char* kUsage =
    "usage: skitter-sim response --f F --zeta Z --r R --dt T --duration D --input "
    "step|ramp-stop|sine\n"
    "                            [--method seed|exact] [--svg FILE]\n"
    "       skitter-sim walk [--legs 4|6|8 | --creature FILE] [--climbing]\n"
    "                        --terrain flat|hills|steps|world|climb\n"
    "                        --path line|square|circle|demo|climb|pillar --seconds S --hz H\n"
    "                        --seed K --json [--trace FILE.csv]\n"
    "       skitter-sim walk --model FILE.glb [--creature FILE] [--explain] [--export-gltf "
    "OUT.glb]\n"
    "                        ... (the rigged model's procedural legs; the course scales with its\n"
    "                        leg length; --export-gltf bakes the walk as the clip skitter_walk)\n"
    "       (world is the game's ground, demo the game's course steered by its autopilot, for a\n"
    "       climber the climbing yard first; --climbing walks on any surface; climb and pillar\n"
    "       are the courses of the climb room)\n"
    "       skitter-sim crowd --count N [--legs 4|6|8 | --creature FILE] --seconds S --hz H\n"
    "                         [--threads T] [--terrain hills|world] [--seed K] --json\n";

int run_response(const std::vector<std::string>& args, std::ostream& out);
int run_walk(const std::vector<std::string>& args, std::ostream& out);
int run_crowd(const std::vector<std::string>& args, std::ostream& out);

}  // namespace skitter::sim
