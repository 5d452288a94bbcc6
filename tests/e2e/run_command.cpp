#include "e2e/run_command.h"

#include <sys/wait.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <sstream>

namespace smc::e2e {
namespace {

std::string quoted(const std::string& argument) {
  // Built character by character: GCC 12 warns falsely (-Wrestrict, PR 105329) on string + literal here.
  std::string out(1, '\'');
  for (const char c : argument) {
    if (c == '\'') {
      for (const char q : {'\'', '\\', '\'', '\''}) out.push_back(q);
    } else {
      out.push_back(c);
    }
  }
  out.push_back('\'');
  return out;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

CommandResult run_stereomocap(const std::vector<std::string>& arguments) {
  const TempFolder scratch("command");
  const std::filesystem::path out_file = scratch.path() / "out.txt";
  const std::filesystem::path err_file = scratch.path() / "err.txt";
  std::string command = quoted(SMC_BINARY);
  for (const std::string& argument : arguments) command.append(" ").append(quoted(argument));
  command.append(" >").append(quoted(out_file.string())).append(" 2>").append(quoted(err_file.string()));
  command.append(" </dev/null");
  const int status = std::system(command.c_str());
  CommandResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  result.out = read_file(out_file);
  result.err = read_file(err_file);
  return result;
}

TempFolder::TempFolder(const std::string& name) {
  std::string pattern = (std::filesystem::temp_directory_path() / ("smc_e2e_" + name + "_XXXXXX")).string();
  if (::mkdtemp(pattern.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + pattern);
  path_ = pattern;
}

TempFolder::~TempFolder() {
  std::error_code ignored;
  std::filesystem::remove_all(path_, ignored);
}

}  // namespace smc::e2e
