#include "content/paint_textures.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <stdexcept>

#include <glm/common.hpp>
#include <glm/vec3.hpp>

namespace content {
namespace {

constexpr int kSize = 256;
constexpr double kPi = 3.14159265358979323846;

using Rgb = glm::dvec3;

// A fixed pseudo-random value in [0, 1) per integer point and seed.
double hash01(int x, int y, int seed) {
  std::uint32_t h = static_cast<std::uint32_t>(x) * 0x8da6b343u ^ static_cast<std::uint32_t>(y) * 0xd8163841u ^
                    static_cast<std::uint32_t>(seed) * 0xcb1ab31fu;
  h ^= h >> 13;
  h *= 0x5bd1e995u;
  h ^= h >> 15;
  return static_cast<double>(h & 0xffffffu) / 16777216.0;
}

int wrap(int i, int period) { return ((i % period) + period) % period; }

// Smooth value noise in [0, 1) over `period_x` by `period_y` lattice cells
// across the image: the lattice wraps, so the noise tiles.
double value_noise(double x, double y, int period_x, int period_y, int seed) {
  const double fx = x / kSize * period_x, fy = y / kSize * period_y;
  const int x0 = static_cast<int>(std::floor(fx)), y0 = static_cast<int>(std::floor(fy));
  const double tx = fx - x0, ty = fy - y0;
  const double sx = tx * tx * (3.0 - 2.0 * tx), sy = ty * ty * (3.0 - 2.0 * ty);
  auto at = [&](int i, int j) { return hash01(wrap(i, period_x), wrap(j, period_y), seed); };
  const double top = at(x0, y0) + sx * (at(x0 + 1, y0) - at(x0, y0));
  const double bottom = at(x0, y0 + 1) + sx * (at(x0 + 1, y0 + 1) - at(x0, y0 + 1));
  return top + sy * (bottom - top);
}
double value_noise(double x, double y, int period, int seed) { return value_noise(x, y, period, period, seed); }

// Octaves of value noise, each twice as fine and half as strong; about 0.5 on average.
double fractal_noise(double x, double y, int period, int octaves, int seed) {
  double sum = 0.0, weight = 0.5, total = 0.0;
  for (int o = 0; o < octaves; ++o) {
    sum += weight * value_noise(x, y, period << o, seed + 101 * o);
    total += weight;
    weight *= 0.5;
  }
  return sum / total;
}

// Where a pixel falls in a running bond of `rows` courses of `per_row` units
// each, every other course shifted by half a unit: the unit's row and column
// and the distance (pixels) to the nearest joint.
struct BondCell {
  int row, column;
  double joint_distance;
};
BondCell running_bond(int x, int y, int rows, int per_row, double shift = 0.5) {
  const double h = static_cast<double>(kSize) / rows, w = static_cast<double>(kSize) / per_row;
  const int row = static_cast<int>(y / h);
  const double offset = (row % 2) * shift * w;
  const double u = std::fmod(x + offset, static_cast<double>(kSize));
  const int column = static_cast<int>(u / w);
  const double dx = std::min(u - column * w, (column + 1) * w - u);
  const double dy = std::min(y - row * h, (row + 1) * h - y);
  return {row, column, std::min(dx, dy)};
}

Rgb brick(int x, int y) {
  const BondCell c = running_bond(x, y, 8, 4);
  if (c.joint_distance < 2.0) return Rgb(0.74, 0.72, 0.67) * (0.9 + 0.2 * fractal_noise(x, y, 32, 2, 7));
  const double tone = hash01(c.column, c.row, 11);
  const Rgb base = glm::mix(Rgb(0.62, 0.27, 0.19), Rgb(0.74, 0.38, 0.27), tone);
  return base * (0.85 + 0.3 * fractal_noise(x, y, 16, 3, 3));
}

Rgb stone(int x, int y) {
  // Ashlar: four courses of blocks whose widths vary from course to course.
  const int row = y / 64;
  const int per_row = 2 + static_cast<int>(hash01(row, 0, 5) * 3.0);  // 2 to 4 blocks
  const BondCell c = running_bond(x, y % 64 + row * 64, 4, per_row, hash01(row, 1, 5));
  if (c.joint_distance < 2.5) return Rgb(0.55, 0.53, 0.50);
  const double tone = hash01(c.column, c.row, 13);
  const Rgb base = glm::mix(Rgb(0.72, 0.69, 0.62), Rgb(0.86, 0.83, 0.76), tone);
  return base * (0.88 + 0.24 * fractal_noise(x, y, 8, 4, 17));
}

Rgb sandstone(int x, int y) {
  const BondCell c = running_bond(x, y, 4, 2);
  const double band = 0.5 + 0.5 * std::sin(2.0 * kPi * (y / 32.0 + 0.3 * fractal_noise(x, y, 4, 2, 21)));
  const Rgb base = glm::mix(Rgb(0.80, 0.67, 0.47), Rgb(0.88, 0.76, 0.56), 0.6 * band + 0.4 * hash01(c.column, c.row, 23));
  if (c.joint_distance < 1.5) return base * 0.8;
  return base * (0.92 + 0.16 * fractal_noise(x, y, 16, 3, 29));
}

Rgb cement(int x, int y) {
  const double n = fractal_noise(x, y, 8, 5, 31);
  const double pores = hash01(x, y, 37) < 0.02 ? 0.85 : 1.0;
  return Rgb(0.62, 0.61, 0.58) * (0.86 + 0.28 * n) * pores;
}

Rgb marble(int x, int y) {
  const double t = fractal_noise(x, y, 4, 5, 41);
  const double vein = std::pow(std::abs(std::sin(2.0 * kPi * (x + y) / kSize * 2.0 + 6.0 * t)), 0.25);
  return glm::mix(Rgb(0.62, 0.62, 0.64), Rgb(0.95, 0.94, 0.92), vein) * (0.97 + 0.06 * fractal_noise(x, y, 32, 2, 43));
}

Rgb plaster(int x, int y) {
  return Rgb(0.93, 0.90, 0.82) * (0.88 + 0.22 * fractal_noise(x, y, 16, 4, 47));
}

Rgb wood(int x, int y) {
  // Vertical boards, eight across, each with its own grain and tone.
  const int board = x / 32;
  const double grain = std::sin(2.0 * kPi * (x / 6.0 + 3.0 * fractal_noise(x, y, 2, 3, 53 + board)));
  const Rgb base = glm::mix(Rgb(0.44, 0.29, 0.16), Rgb(0.58, 0.40, 0.24), hash01(board, 0, 59));
  if (x % 32 < 2) return base * 0.55;
  return base * (0.9 + 0.12 * grain);
}

Rgb roof_tile(int x, int y) {
  // Overlapping round-ended tiles, eight rows of eight, each row shifted by half.
  const int row = y / 32;
  const double u = std::fmod(x + (row % 2) * 16.0, static_cast<double>(kSize));
  const double cx = std::fmod(u, 32.0) - 16.0, cy = y % 32;
  const double r = std::sqrt(cx * cx + (cy - 8.0) * (cy - 8.0) * (cy > 8.0 ? 1.0 : 0.0));
  const double shade = r > 15.0 ? 0.55 : 1.0 - 0.35 * (cy / 32.0);
  const Rgb base = glm::mix(Rgb(0.56, 0.22, 0.15), Rgb(0.66, 0.30, 0.20), hash01(static_cast<int>(u / 32.0), row, 61));
  return base * shade * (0.92 + 0.16 * fractal_noise(x, y, 16, 2, 67));
}

Rgb slate(int x, int y) {
  const BondCell c = running_bond(x, y, 8, 4);
  if (c.joint_distance < 1.5) return Rgb(0.16, 0.17, 0.19);
  const Rgb base = glm::mix(Rgb(0.27, 0.29, 0.33), Rgb(0.36, 0.38, 0.42), hash01(c.column, c.row, 71));
  return base * (0.9 + 0.2 * fractal_noise(x, y, 32, 2, 73));
}

Rgb copper(int x, int y) {
  // Verdigris: patina over bronze, in standing-seam panels.
  const double patina = fractal_noise(x, y, 4, 5, 79);
  const Rgb c = glm::mix(Rgb(0.52, 0.40, 0.25), Rgb(0.40, 0.70, 0.60), std::clamp(1.6 * patina - 0.2, 0.0, 1.0));
  return x % 64 < 3 ? c * 0.7 : c;
}

Rgb steel(int x, int y) {
  // Brushed panels: streaks along x, a seam every quarter.
  const double streak = value_noise(x, y, 4, 128, 83) * 0.6 + value_noise(x, y, 8, 256, 89) * 0.4;
  const Rgb c = Rgb(0.46, 0.48, 0.51) * (0.9 + 0.2 * streak);
  return (x % 128 < 2 || y % 128 < 2) ? c * 0.6 : c;
}

Rgb glass(int x, int y) {
  // Two by two panes in mullions, a sky reflection running down each pane.
  const int px = x % 128, py = y % 128;
  if (px < 6 || py < 6) return Rgb(0.22, 0.24, 0.27);
  const double sky = 1.0 - py / 128.0;
  const double streak = 0.5 + 0.5 * std::sin(2.0 * kPi * (px + py) / 96.0);
  return glm::mix(Rgb(0.30, 0.46, 0.56), Rgb(0.62, 0.76, 0.84), 0.6 * sky + 0.25 * streak);
}

struct Generator {
  PaintTexture paint;
  Rgb (*pixel)(int x, int y);
};

const std::vector<Generator>& generators() {
  // The colours are the images' averages (the content test checks them).
  static const std::vector<Generator> all = {
      {{"cement", {0.62f, 0.61f, 0.58f, 1.0f}, 2.0}, cement},
      {{"brick", {0.68f, 0.38f, 0.29f, 1.0f}, 0.6}, brick},
      {{"stone", {0.76f, 0.73f, 0.67f, 1.0f}, 2.4}, stone},
      {{"sandstone", {0.83f, 0.71f, 0.51f, 1.0f}, 2.0}, sandstone},
      {{"marble", {0.90f, 0.90f, 0.88f, 1.0f}, 2.0}, marble},
      {{"plaster", {0.92f, 0.89f, 0.81f, 1.0f}, 2.0}, plaster},
      {{"wood", {0.45f, 0.30f, 0.17f, 1.0f}, 1.6}, wood},
      {{"roof-tile", {0.46f, 0.20f, 0.13f, 1.0f}, 1.2}, roof_tile},
      {{"slate", {0.29f, 0.31f, 0.35f, 1.0f}, 1.2}, slate},
      {{"copper", {0.44f, 0.58f, 0.46f, 1.0f}, 3.0}, copper},
      {{"steel", {0.45f, 0.47f, 0.50f, 1.0f}, 3.0}, steel},
      {{"glass", {0.41f, 0.55f, 0.64f, 1.0f}, 3.0}, glass},
  };
  return all;
}

}  // namespace

const std::vector<PaintTexture>& paint_textures() {
  static const std::vector<PaintTexture> all = [] {
    std::vector<PaintTexture> out;
    for (const Generator& g : generators()) out.push_back(g.paint);
    return out;
  }();
  return all;
}

const PaintTexture* find_paint_texture(const std::string& name) {
  for (const PaintTexture& p : paint_textures())
    if (p.name == name) return &p;
  return nullptr;
}

PaintImage make_paint_image(const std::string& name) {
  const auto& all = generators();
  const auto it = std::find_if(all.begin(), all.end(), [&](const Generator& g) { return g.paint.name == name; });
  if (it == all.end()) throw std::invalid_argument("no paint named '" + name + "'");
  PaintImage image{kSize, kSize, std::vector<std::uint8_t>(std::size_t(kSize) * kSize * 4)};
  for (int y = 0; y < kSize; ++y)
    for (int x = 0; x < kSize; ++x) {
      const Rgb c = glm::clamp(it->pixel(x, y), Rgb(0.0), Rgb(1.0));
      std::uint8_t* p = &image.rgba[(std::size_t(y) * kSize + x) * 4];
      for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(c[k] * 255.0));
      p[3] = 255;
    }
  return image;
}

}  // namespace content
