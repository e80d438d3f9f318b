// The ground grid as line geometry: much cheaper on CPU rasterisers than a full-screen
// procedural grid, and exact at any distance.
#pragma once

#include "engine/camera.hpp"
#include "engine/scene.hpp"

#include <vector>

namespace engine {

/// Line-list vertices of the grid on the plane y = 0 around the camera target.
/// The spacing grows by `major_every` until minor lines are at least `min_pixel_spacing`
/// apart at the target distance and there are at most `max_lines_per_axis` lines, so the
/// grid never turns into noise. Alpha fades out towards the edge of the square. The world
/// x axis (z = 0) is drawn red, the z axis (x = 0) blue.
std::vector<LineVertex> make_grid_lines(const GridSettings& grid, const Camera& camera, float viewport_height,
                                        float min_pixel_spacing = 8.0f, int max_lines_per_axis = 201);

}  // namespace engine
