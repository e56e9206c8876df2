#pragma once
// The [consensus] table of split files, also read by scenario files (whose values override
// the split's for the receding-horizon MPC). Private to core/src/config.
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/consensus_settings.hpp>

namespace dwmpc {

/// Keys present in c overwrite cs; absent keys keep its values. Errors name file and key.
void readConsensusTable(const TomlTable& c, ConsensusSettings& cs);

}  // namespace dwmpc
