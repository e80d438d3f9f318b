#include "cli_runner.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "engine/png.hpp"

namespace clitest {

std::string quote(const std::filesystem::path& p) {
  std::string s = "'";
  for (char c : p.string()) s += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return s + "'";
}

RunResult run(const std::string& args, const std::filesystem::path& scratch) {
  const auto out = scratch / "stdout.txt", err = scratch / "stderr.txt";
  const std::string cmd = "ARCHCOLLAGE_VALIDATION=1 ARCHCOLLAGE_LIBRARY=" + quote(scratch / "library.sqlite") + " " +
                          quote(ARCHCOLLAGE_EXE) + " " + args + " >" + quote(out) + " 2>" + quote(err) + " </dev/null";
  const int status = std::system(cmd.c_str());
  RunResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
  auto slurp = [](const std::filesystem::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

std::filesystem::path write_textured_box(const std::filesystem::path& dir, unsigned char r, unsigned char g,
                                         unsigned char b) {
  engine::RgbaImage image{4, 4, {}};
  for (int i = 0; i < 16; ++i) image.pixels.insert(image.pixels.end(), {r, g, b, 255});
  engine::write_png(dir / "box.png", image);
  std::ofstream(dir / "box.mtl") << "newmtl painted\nKd 1 1 1\nmap_Kd box.png\n";
  // Every corner at the texture's middle; faces wound outwards.
  std::ofstream(dir / "box.obj")
      << "mtllib box.mtl\nv 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\nvt 0.5 0.5\n"
         "usemtl painted\nf 1/1 4/1 3/1 2/1\nf 5/1 6/1 7/1 8/1\nf 1/1 2/1 6/1 5/1\nf 2/1 3/1 7/1 6/1\n"
         "f 3/1 4/1 8/1 7/1\nf 4/1 1/1 5/1 8/1\n";
  return dir / "box.obj";
}

}  // namespace clitest
