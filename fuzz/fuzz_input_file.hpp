#pragma once
// The readers take file paths (their messages name the file): each input is written to a
// file of its own in the temporary directory first.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <string>

namespace dwmpc::fuzz {

/// A temporary file holding one fuzz input, removed when this goes out of scope.
class InputFile {
 public:
  InputFile(const uint8_t* data, size_t size, const char* suffix, const std::string& directory = "/tmp") {
    path_ = directory + "/dwmpc_fuzz_" + std::to_string(::getpid()) + suffix;
    if (FILE* f = std::fopen(path_.c_str(), "wb")) {
      if (size) std::fwrite(data, 1, size, f);
      std::fclose(f);
    }
  }
  ~InputFile() { std::remove(path_.c_str()); }
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

}  // namespace dwmpc::fuzz
