#pragma once
// Subcommands run inside CLI11 callbacks; the exit code they decide is handed back to main here.
namespace mesosph::app {
void set_exit_code(int code);
int command_exit_code();
}  // namespace mesosph::app
