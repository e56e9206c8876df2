// libFuzzer harness: the readers `dwmpc robot init` adds on arbitrary bytes: the SRDF's
// postures, and collision meshes as STL, OBJ and COLLADA. Any input must be read or end in
// a ModelError; a crash, a hang or another exception is a finding.
#include <spdlog/spdlog.h>

#include <cstdint>
#include <dwmpc/model/mesh_vertices.hpp>
#include <dwmpc/model/model_error.hpp>
#include <dwmpc/model/srdf.hpp>

#include "fuzz_input_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  spdlog::set_level(spdlog::level::off);
  for (const char* suffix : {".srdf", ".stl", ".obj", ".dae"}) {
    const dwmpc::fuzz::InputFile file(data, size, suffix);
    try {
      if (std::string(suffix) == ".srdf")
        (void)dwmpc::loadSrdfPostures(file.path());
      else
        (void)dwmpc::loadMeshVertices(file.path());
    } catch (const dwmpc::ModelError&) {
    }
  }
  return 0;
}
