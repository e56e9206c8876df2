#include <sys/stat.h>

#include <dwmpc/util/input_file.hpp>

namespace dwmpc {

std::string inputFileProblem(const std::string& path, const std::string& what, std::uintmax_t max_bytes) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) return "cannot open " + what + " file '" + path + "'";
  if (S_ISDIR(st.st_mode)) return path + ": is a directory (expected a " + what + " file)";
  if (!S_ISREG(st.st_mode)) return path + ": not a regular file (expected a " + what + " file)";
  if (static_cast<std::uintmax_t>(st.st_size) > max_bytes)
    return path + ": " + std::to_string(st.st_size) + " bytes (a " + what + " file is at most " +
           std::to_string(max_bytes >> 20) + " MiB)";
  return "";
}

}  // namespace dwmpc
