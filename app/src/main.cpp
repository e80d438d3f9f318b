#include <string>
#include <vector>

#include "commands.hpp"
#include "memory_policy.hpp"

int main(int argc, char** argv) {
  app::keep_freed_memory_for_reuse();
  const std::vector<std::string> args(argv + 1, argv + argc);
  return app::run_cli(args);
}
