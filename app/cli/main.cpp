#include <csignal>
#include <string>
#include <vector>

#include "commands.hpp"
#include "memory_policy.hpp"

int main(int argc, char** argv) {
  // A file-size limit (ulimit -f) then fails the write like a full disk,
  // which every save reports and survives, instead of killing the program
  // half way through one.
  std::signal(SIGXFSZ, SIG_IGN);
  app::keep_freed_memory_for_reuse();
  const std::vector<std::string> args(argv + 1, argv + argc);
  return app::run_cli(args);
}
