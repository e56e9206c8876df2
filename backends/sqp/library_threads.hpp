#pragma once
// The one process-wide setting the sqp backend makes, and only when its option
// limit_library_threads is on (the default).

namespace dwmpc::sqp {

/// Debian's CHOLMOD runs its supernodal updates on a fixed four OpenMP threads and
/// OpenBLAS on its own pool; on a small machine, and with subsystems already solved in
/// parallel, those threads contend (hundreds of futex waits per iteration, about a third
/// of the wall time). This turns on OpenMP's dynamic mode for the calling thread, so that
/// the runtime shrinks the team to what the machine has free, and runs BLAS
/// single-threaded. The symbols are looked up at run time because which OpenMP and BLAS
/// CHOLMOD uses is the system's choice.
void limitLibraryThreads();

}  // namespace dwmpc::sqp
