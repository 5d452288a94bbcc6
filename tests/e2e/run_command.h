// Runs the stereomocap binary with arguments and captures its exit code, standard output and error.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace smc::e2e {

struct CommandResult {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CommandResult run_stereomocap(const std::vector<std::string>& arguments);

// A fresh temporary folder removed when the object goes out of scope.
class TempFolder {
 public:
  explicit TempFolder(const std::string& name);
  ~TempFolder();
  TempFolder(const TempFolder&) = delete;
  TempFolder& operator=(const TempFolder&) = delete;
  const std::filesystem::path& path() const { return path_; }

 private:
  std::filesystem::path path_;
};

}  // namespace smc::e2e
