// skitter-sim response: the step, ramp-stop or sine response of one scalar second-order dynamics,
// printed as CSV (t,x,y), one row per fixed step from t = 0, optionally drawn as an SVG plot.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "commands.hpp"
#include "skitter/anim/second_order_dynamics.hpp"
#include "skitter/cli/args.hpp"
#include "skitter/core/atomic_file.hpp"
#include "skitter/core/quote.hpp"
#include "svg_plot.hpp"

namespace skitter::sim {
namespace {

// More rows than this is almost certainly a mistyped --dt; refuse rather than print gigabytes.
constexpr double kMaxRows = 1e7;

enum class InputShape { kStep, kRampStop, kSine };

InputShape parse_input(const std::string& name) {
  if (name == "step") return InputShape::kStep;
  if (name == "ramp-stop") return InputShape::kRampStop;
  if (name == "sine") return InputShape::kSine;
  throw cli::UsageError("option --input: unknown input " + core::quoted_excerpt(name) +
                        " (expected step, ramp-stop or sine)");
}

double input_at(InputShape shape, double t) {
  switch (shape) {
    case InputShape::kStep:
      return t < 0.5 ? 0.0 : 1.0;
    case InputShape::kRampStop:
      return std::min(t, 2.0);
    case InputShape::kSine:
      return std::sin(2.0 * std::numbers::pi * 0.7 * t);
  }
  return 0.0;
}

anim::DynamicsMethod parse_method(const std::string& name) {
  if (name == "exact") return anim::DynamicsMethod::kExact;
  if (name == "seed") return anim::DynamicsMethod::kSeed;
  throw cli::UsageError("option --method: unknown method " + core::quoted_excerpt(name) +
                        " (expected seed or exact)");
}

// Times: up to 10 significant digits (i * dt, so mostly short decimals).
std::string format(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.10g", v);
  return buffer;
}

// Values: always 10 significant digits, trailing zeros kept (a float round-trips with 9).
std::string format_value(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%#.10g", v);
  return buffer;
}

std::string short_format(double v) {
  char buffer[40];
  std::snprintf(buffer, sizeof buffer, "%.6g", v);
  return buffer;
}

}  // namespace

int run_response(const std::vector<std::string>& args, std::ostream& out) {
  const cli::Args cli(args, {"f", "zeta", "r", "dt", "duration", "input", "method", "svg"}, {});
  if (cli.help()) {
    out << kUsage;
    return 0;
  }

  // Everything is checked before the first line is written: a bad argument prints no CSV.
  anim::DynamicsParams params;
  params.frequency_hz = static_cast<float>(cli.required_number("f"));
  params.damping = static_cast<float>(cli.required_number("zeta"));
  params.response = static_cast<float>(cli.required_number("r"));
  const double dt = cli.required_number("dt");
  const double duration = cli.required_number("duration");
  const InputShape shape = parse_input(cli.required_text("input"));
  const anim::DynamicsMethod method = parse_method(cli.text("method", "exact"));
  // The dynamics run in float: a value outside float range is as invalid as a negative one.
  if (!(params.frequency_hz > 0.0f) || !std::isfinite(params.frequency_hz)) {
    throw cli::UsageError("option --f must be > 0 and within float range (got " +
                          cli.required_text("f") + ")");
  }
  if (!(params.damping >= 0.0f) || !std::isfinite(params.damping)) {
    throw cli::UsageError("option --zeta must be >= 0 and within float range (got " +
                          cli.required_text("zeta") + ")");
  }
  if (!std::isfinite(params.response)) {
    throw cli::UsageError("option --r must be within float range (got " + cli.required_text("r") +
                          ")");
  }
  if (!(dt > 0.0))
    throw cli::UsageError("option --dt must be > 0 (got " + cli.required_text("dt") + ")");
  if (!(static_cast<float>(dt) > 0.0f) || !std::isfinite(static_cast<float>(dt))) {
    throw cli::UsageError("option --dt must be within float range (got " + cli.required_text("dt") +
                          ")");
  }
  if (!(duration >= 0.0)) {
    throw cli::UsageError("option --duration must be >= 0 (got " + cli.required_text("duration") +
                          ")");
  }
  // floor(D/T) steps; the small allowance keeps D = 4, T = 0.02 at 200 despite rounding.
  const double steps = std::floor(duration / dt * (1.0 + 1e-12));
  if (steps + 1.0 > kMaxRows) {
    throw cli::UsageError("--duration / --dt gives more than 1e7 rows; use a larger --dt");
  }
  // Created before the CSV, so an unwritable folder fails before any output.
  std::optional<core::AtomicFile> svg_file;
  if (cli.has("svg")) svg_file.emplace(cli.required_text("svg"));

  const auto rows = static_cast<std::size_t>(steps) + 1;
  std::vector<double> times(rows), inputs(rows), outputs(rows);
  const float step = static_cast<float>(dt);
  anim::ScalarDynamics dynamics(params, static_cast<float>(input_at(shape, 0.0)), method);
  for (std::size_t i = 0; i < rows; ++i) {
    const double t = static_cast<double>(i) * dt;
    times[i] = t;
    inputs[i] = input_at(shape, t);
    outputs[i] = i == 0 ? dynamics.value() : dynamics.update(step, static_cast<float>(inputs[i]));
  }

  out << "t,x,y\n";
  for (std::size_t i = 0; i < rows; ++i) {
    out << format(times[i]) << ',' << format_value(inputs[i]) << ',' << format_value(outputs[i])
        << '\n';
  }

  if (svg_file) {
    SvgPlot plot;
    plot.title = std::string("Response to ") + cli.required_text("input") +
                 ": f = " + short_format(params.frequency_hz) +
                 " Hz, zeta = " + short_format(params.damping) +
                 ", r = " + short_format(params.response) + ", dt = " + short_format(dt) + " s (" +
                 anim::to_string(method) + ")";
    plot.x_label = "time t (s)";
    plot.y_label = "value";
    plot.x = times;
    plot.series.push_back({"input x", "#1f77b4", inputs});
    plot.series.push_back({"output y", "#d62728", outputs});
    write_svg_plot(svg_file->stream(), plot);
    svg_file->commit();
  }
  return 0;
}

}  // namespace skitter::sim
