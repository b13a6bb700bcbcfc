#include "app/option_checks.h"

#include <cstdlib>

namespace vfs::app {

CLI::Validator number_check(const std::function<std::string(double)>& problem, const std::string& name) {
  return CLI::Validator(
      [problem](std::string& text) -> std::string {
        char* end = nullptr;
        const double x = std::strtod(text.c_str(), &end);
        if (text.empty() || end != text.c_str() + text.size()) return "expected a number, got '" + text + "'";
        return problem(x);
      },
      "", name);
}

}  // namespace vfs::app
