// Closed, consistently oriented building blocks for the procedural source
// buildings. Every function appends one closed manifold shell to the mesh
// (outward normals, y up, metres) and keeps flat sides as single n-gons, as
// modelling tools and game assets do, so snapping and deformation have real
// planar faces to work with.
#pragma once

#include <vector>

#include "tools/polygon_mesh.hpp"

namespace content {

using tools::PolygonMesh;
using tools::Vec2;
using tools::Vec3;

/// A polygon in the ground plane, (x, z), counter-clockwise seen from above (+y).
using Outline = std::vector<Vec2>;

Outline rectangle(double cx, double cz, double half_x, double half_z);
/// Regular n-gon of circumradius r; the first vertex at angle `phase` from +x.
Outline regular_polygon(double cx, double cz, double r, int n, double phase = 0.0);

/// Vertical prism: `outline` swept from height y0 to y1. Bottom and top are single n-gons.
void add_prism(PolygonMesh& m, const Outline& outline, double y0, double y1, PolygonMesh::Index material);
/// Tapered prism: the top outline is the bottom one scaled by `top_scale` about its centroid.
/// top_scale 0 gives a pyramid with an apex.
void add_frustum(PolygonMesh& m, const Outline& outline, double y0, double y1, double top_scale,
                 PolygonMesh::Index material);
void add_box(PolygonMesh& m, const Vec3& min, const Vec3& max, PolygonMesh::Index material);
/// Gable roof over the rectangle [x0,x1]×[z0,z1], ridge along x, eaves at y0, ridge at y0 + height.
void add_gable_roof(PolygonMesh& m, double x0, double x1, double z0, double z1, double y0, double height,
                    PolygonMesh::Index material);
/// Hemispherical dome on a flat n-gon base at height y0: `rings` bands of quads closed by a triangle fan.
void add_dome(PolygonMesh& m, double cx, double cz, double y0, double radius, int segments, int rings,
              PolygonMesh::Index material);
/// A profile in the xy plane (counter-clockwise seen from +z) extruded from z0 to z1.
void add_extrusion_z(PolygonMesh& m, const std::vector<Vec2>& profile_xy, double z0, double z1,
                     PolygonMesh::Index material);
/// A square beam of the given thickness from p0 to p1 (any direction).
void add_beam(PolygonMesh& m, const Vec3& p0, const Vec3& p1, double thickness, PolygonMesh::Index material);
/// Merlons (crenellation teeth) along the closed outline: boxes of `size` standing at height y0.
void add_crenellations(PolygonMesh& m, const Outline& outline, double y0, double height, double size,
                       PolygonMesh::Index material);

}  // namespace content
