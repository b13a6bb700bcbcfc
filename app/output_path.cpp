#include "app/output_path.h"

#include <filesystem>

#include "io/scene.h"

namespace vfs::app {

void refuse_bad_output(const std::string& output, const std::vector<std::string>& inputs,
                       const std::string& option) {
  namespace fs = std::filesystem;
  const std::string at = option + " '" + output + "'";
  if (output.empty()) throw InputError(option + ": the output path is empty");
  std::error_code ec;
  if (fs::is_directory(output, ec)) throw InputError(at + ": is a folder, not a file");
  const fs::path folder = fs::path(output).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec))
    throw InputError(at + ": folder '" + folder.string() + "' does not exist");
  // The same file under another name (a link, "./x") counts too.
  for (const std::string& in : inputs)
    if (!in.empty() && fs::exists(output, ec) && fs::equivalent(output, in, ec))
      throw InputError(at + ": is the input file '" + in + "', which writing would destroy");
}

}  // namespace vfs::app
