#pragma once
// A minimal "--name value" / "--flag" parser for the skitter-sim subcommands. Every value is parsed
// strictly: a malformed number, an unknown option or a missing value throws CliError naming it.

#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

namespace skitter::sim {

struct CliError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class CliArgs {
 public:
  // options: names that take a value; flags: names that do not. Names without the leading "--".
  CliArgs(const std::vector<std::string>& args, const std::set<std::string>& options,
          const std::set<std::string>& flags);

  bool has(const std::string& name) const;
  std::string text(const std::string& name, const std::string& fallback) const;
  std::string required_text(const std::string& name) const;
  // Finite numbers only; range checks stay with the caller, who knows the valid range.
  double number(const std::string& name, double fallback) const;
  double required_number(const std::string& name) const;
  long long integer(const std::string& name, long long fallback) const;

 private:
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace skitter::sim
