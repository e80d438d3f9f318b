// Texture coordinates for a surface material painted on a whole component.
#pragma once

#include "tools/polygon_mesh.hpp"

namespace tools {

/// Sets every corner's texture coordinates by projecting its face onto the
/// axis plane facing it most squarely (box projection), in units of
/// `repeat_size`: one copy of a tiling texture covers repeat_size x
/// repeat_size model units. Walls get v up the y axis, so bricks and boards
/// stand upright; seen from outside no face is mirrored. Coordinates start
/// at the mesh's bounding-box minimum, so they stay small (float-exact on
/// the GPU) for models far from the origin, and the pattern moves with the
/// component. Replaces any coordinates the mesh had.
/// \pre repeat_size > 0 and finite
/// \throw std::invalid_argument otherwise.
void project_box_uvs(PolygonMesh& mesh, double repeat_size);

}  // namespace tools
