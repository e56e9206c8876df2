#pragma once
// The [consensus] table of split files, also read by scenario files (whose values override
// the split's for the receding-horizon MPC). Private to subsystems/src.
#include <dwmpc/config/toml_reader.hpp>
#include <dwmpc/subsystems/consensus_settings.hpp>

namespace dwmpc {

/// The keys present in c; errors name file and key.
ConsensusOverrides readConsensusTable(const TomlTable& c);

}  // namespace dwmpc
