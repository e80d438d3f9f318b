// Shared by the engine tests: one validated Context per test process, and a fixture that
// fails every test during which the validation layer reported anything.
#pragma once

#include "test_support.hpp"

#include <engine/engine.hpp>
#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace enginetest {

/// Every validation message of this process, including those emitted while a Context is
/// destroyed (the destructor can report leaked objects).
inline std::vector<std::string>& all_messages() {
  static std::vector<std::string> messages;
  return messages;
}

inline engine::ContextCreateInfo validated(engine::ContextCreateInfo info = {}) {
  info.enable_validation = true;
  info.on_validation_message = [](const std::string& m) { all_messages().push_back(m); };
  return info;
}

/// Owns the shared Context; on tear-down destroys it and fails if that produced messages.
class ContextEnvironment : public ::testing::Environment {
 public:
  static engine::Context& context() {
    if (!instance().context_) instance().context_ = std::make_unique<engine::Context>(validated());
    return *instance().context_;
  }
  /// Registered with gtest before main() by environment.cpp.
  static ContextEnvironment& instance();
  void TearDown() override {
    const std::size_t before = all_messages().size();
    context_.reset();
    for (std::size_t i = before; i < all_messages().size(); ++i)
      ADD_FAILURE() << "validation message while destroying the context: " << all_messages()[i];
  }

 private:
  std::unique_ptr<engine::Context> context_;
};

/// Base fixture: any validation message during the test fails it (and is printed).
class EngineTest : public ::testing::Test {
 protected:
  static engine::Context& context() { return ContextEnvironment::context(); }
  void SetUp() override { first_message_ = all_messages().size(); }
  void TearDown() override {
    for (std::size_t i = first_message_; i < all_messages().size(); ++i)
      ADD_FAILURE() << "validation message: " << all_messages()[i];
  }

 private:
  std::size_t first_message_ = 0;
};

inline int channel_difference(std::array<uint8_t, 4> a, std::array<uint8_t, 4> b) {
  int d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(int(a[c]) - int(b[c])));
  return d;
}

/// Compares `image` with tests/engine/golden/<name>.png: fails when more than
/// `max_bad_fraction` of the pixels differ by more than `tolerance` in some channel
/// (rasterisation rules differ slightly between devices at triangle edges), or
/// when the differing pixels include a solid 3x3 block anywhere. Edge jitter
/// moves one-pixel bands; a block means a feature (a point sprite, a thick
/// line, a small face) is missing, added or moved, however few pixels it has.
/// Regenerate all goldens with ARCHCOLLAGE_UPDATE_GOLDEN=1 ./engine_tests, then look at them.
inline void expect_matches_golden(const engine::RgbaImage& image, const std::string& name, int tolerance = 12,
                                  double max_bad_fraction = 0.01) {
  const std::filesystem::path golden = testsupport::source_dir() / "tests/engine/golden" / (name + ".png");
  if (const char* update = std::getenv("ARCHCOLLAGE_UPDATE_GOLDEN"); update && std::string(update) == "1") {
    engine::write_png(golden, image);
    std::printf("updated golden %s\n", golden.string().c_str());
    return;
  }
  ASSERT_TRUE(std::filesystem::exists(golden))
      << golden << " is missing; create it with ARCHCOLLAGE_UPDATE_GOLDEN=1 and check it by eye";
  const engine::RgbaImage expected = engine::read_image(golden);
  ASSERT_EQ(expected.width, image.width);
  ASSERT_EQ(expected.height, image.height);
  engine::RgbaImage diff{image.width, image.height, std::vector<uint8_t>(image.pixels.size(), 255)};
  std::size_t bad = 0;
  for (uint32_t y = 0; y < image.height; ++y)
    for (uint32_t x = 0; x < image.width; ++x) {
      const int d = channel_difference(image.at(x, y), expected.at(x, y));
      const std::size_t i = (std::size_t(y) * image.width + x) * 4;
      diff.pixels[i] = diff.pixels[i + 1] = diff.pixels[i + 2] = uint8_t(255 - std::min(255, d * 4));
      if (d > tolerance) ++bad;
    }
  auto is_bad = [&](uint32_t x, uint32_t y) {
    return channel_difference(image.at(x, y), expected.at(x, y)) > tolerance;
  };
  std::optional<std::pair<uint32_t, uint32_t>> block;
  for (uint32_t y = 1; y + 1 < image.height && !block; ++y)
    for (uint32_t x = 1; x + 1 < image.width && !block; ++x) {
      bool solid = true;
      for (int dy = -1; dy <= 1 && solid; ++dy)
        for (int dx = -1; dx <= 1 && solid; ++dx) solid = is_bad(x + dx, y + dy);
      if (solid) block = std::pair{x, y};
    }
  const double fraction = double(bad) / (double(image.width) * image.height);
  if (fraction > max_bad_fraction || block) {
    const std::filesystem::path dir = testsupport::scratch_dir("golden-" + name);
    engine::write_png(dir / "actual.png", image);
    engine::write_png(dir / "diff.png", diff);
    ADD_FAILURE() << name << ": " << bad << " pixels (" << fraction * 100 << "%) differ by more than " << tolerance
                  << (block ? "; a solid 3x3 block of them around (" + std::to_string(block->first) + ", " +
                                  std::to_string(block->second) + ")"
                            : std::string())
                  << "; actual and diff images in " << dir;
  }
}

}  // namespace enginetest
