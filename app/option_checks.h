#pragma once
// Validators for numeric options. CLI11's own range checks let NaN through
// and print their bounds to hundreds of digits; these reuse the scene
// file's rules and words (io/scene.h), so --tol and `tolerance:` agree.
#include <CLI/CLI.hpp>

#include <functional>
#include <string>

namespace vfs::app {

// `problem(x)` says what is wrong with x, or "" when it is fine.
CLI::Validator number_check(const std::function<std::string(double)>& problem, const std::string& name);

}  // namespace vfs::app
