#include <mujoco/mujoco.h>

#include <cstdlib>
#include <cstring>
#include <dwmpc/mujoco/mjcf_validation.hpp>
#include <memory>

namespace dwmpc {

std::string mujocoRefusal(const std::string& mjcf_text) {
  auto vfs = std::make_unique<mjVFS>();  // about 2 MB of fixed tables: not on the stack
  mj_defaultVFS(vfs.get());
  const char* name = "dwmpc_validation.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), name, static_cast<int>(mjcf_text.size())) != 0)
    return "MuJoCo's virtual file system refused the model text";
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), name)], mjcf_text.data(), mjcf_text.size());
  char error[1000] = "";
  mjModel* m = mj_loadXML(name, vfs.get(), error, sizeof(error));
  mj_deleteVFS(vfs.get());
  if (!m) {
    std::string message = error[0] ? error : "MuJoCo cannot load it";
    // MuJoCo names the line of the element it refuses: quote it.
    if (const auto at = message.find("line = "); at != std::string::npos) {
      const int line = std::atoi(message.c_str() + at + 7);
      std::size_t begin = 0;
      for (int l = 1; l < line && begin != std::string::npos; ++l) begin = mjcf_text.find('\n', begin) + 1;
      if (line > 0 && begin != std::string::npos && begin < mjcf_text.size()) {
        const std::size_t end = mjcf_text.find('\n', begin);
        std::string text =
            mjcf_text.substr(begin, end == std::string::npos ? std::string::npos : end - begin);
        text.erase(0, text.find_first_not_of(' '));
        message += " (line " + std::to_string(line) + ": " + text.substr(0, 300) + ")";
      }
    }
    return message;
  }
  mj_deleteModel(m);
  return "";
}

}  // namespace dwmpc
