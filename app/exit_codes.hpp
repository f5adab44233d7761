#pragma once

namespace mesosph::app {
// DESIGN.md's exit codes: 0 done, 2 bad input (nothing written), 3 the run went unstable.
inline constexpr int kExitOk = 0;
inline constexpr int kExitFailure = 1;
inline constexpr int kExitBadInput = 2;
inline constexpr int kExitUnstable = 3;
}  // namespace mesosph::app
