#include "cli_args.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace skitter::sim {

CliArgs::CliArgs(const std::vector<std::string>& args, const std::set<std::string>& options,
                 const std::set<std::string>& flags) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg.rfind("--", 0) != 0) throw CliError("unexpected argument '" + arg + "'");
    const std::string name = arg.substr(2);
    if (flags.count(name)) {
      flags_.insert(name);
    } else if (options.count(name)) {
      if (i + 1 >= args.size()) throw CliError("option --" + name + " needs a value");
      values_[name] = args[++i];
    } else {
      throw CliError("unknown option '" + arg + "'");
    }
  }
}

bool CliArgs::has(const std::string& name) const {
  return flags_.count(name) > 0 || values_.count(name) > 0;
}

std::string CliArgs::text(const std::string& name, const std::string& fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : it->second;
}

std::string CliArgs::required_text(const std::string& name) const {
  const auto it = values_.find(name);
  if (it == values_.end()) throw CliError("missing required option --" + name);
  return it->second;
}

namespace {
double parse_number(const std::string& name, const std::string& value) {
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || errno == ERANGE ||
      !std::isfinite(v)) {
    throw CliError("option --" + name + ": '" + value + "' is not a finite number");
  }
  return v;
}
}  // namespace

double CliArgs::number(const std::string& name, double fallback) const {
  const auto it = values_.find(name);
  return it == values_.end() ? fallback : parse_number(name, it->second);
}

double CliArgs::required_number(const std::string& name) const {
  return parse_number(name, required_text(name));
}

long long CliArgs::integer(const std::string& name, long long fallback) const {
  const auto it = values_.find(name);
  if (it == values_.end()) return fallback;
  errno = 0;
  char* end = nullptr;
  const long long v = std::strtoll(it->second.c_str(), &end, 10);
  if (it->second.empty() || end != it->second.c_str() + it->second.size() || errno == ERANGE) {
    throw CliError("option --" + name + ": '" + it->second + "' is not an integer");
  }
  return v;
}

}  // namespace skitter::sim
