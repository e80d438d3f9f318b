#include "polygon_overlap.hpp"

#include <list>

#include <CGAL/Boolean_set_operations_2.h>
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Polygon_2.h>
#include <CGAL/Polygon_with_holes_2.h>

namespace tools::detail {

namespace {

using Kernel = CGAL::Exact_predicates_exact_constructions_kernel;
using Polygon = CGAL::Polygon_2<Kernel>;
using PolygonWithHoles = CGAL::Polygon_with_holes_2<Kernel>;

std::optional<PolygonWithHoles> to_cgal(const std::vector<std::vector<Vec2>>& loops) {
  std::vector<Polygon> polygons;
  for (const auto& loop : loops) {
    if (loop.size() < 3) continue;
    Polygon p;
    for (const Vec2& v : loop) p.push_back(Kernel::Point_2(v.x, v.y));
    // The booleans' preconditions are unchecked in release builds, so a
    // self-intersecting loop must be refused here rather than passed on.
    if (!p.is_simple()) return std::nullopt;
    polygons.push_back(std::move(p));
  }
  if (polygons.empty()) return std::nullopt;
  std::size_t outer = 0;
  for (std::size_t i = 1; i < polygons.size(); ++i)
    if (CGAL::abs(polygons[i].area()) > CGAL::abs(polygons[outer].area())) outer = i;
  std::swap(polygons[0], polygons[outer]);
  if (polygons[0].is_clockwise_oriented()) polygons[0].reverse_orientation();
  for (std::size_t i = 1; i < polygons.size(); ++i)
    if (polygons[i].is_counterclockwise_oriented()) polygons[i].reverse_orientation();
  return PolygonWithHoles(polygons[0], polygons.begin() + 1, polygons.end());
}

}  // namespace

std::optional<double> intersection_area(const std::vector<std::vector<Vec2>>& a,
                                        const std::vector<std::vector<Vec2>>& b) {
  const auto pa = to_cgal(a);
  const auto pb = to_cgal(b);
  if (!pa || !pb) return std::nullopt;
  std::list<PolygonWithHoles> pieces;
  CGAL::intersection(*pa, *pb, std::back_inserter(pieces));
  Kernel::FT area = 0;
  for (const PolygonWithHoles& piece : pieces) {
    area += piece.outer_boundary().area();
    for (auto h = piece.holes_begin(); h != piece.holes_end(); ++h) area -= CGAL::abs(h->area());
  }
  return CGAL::to_double(area);
}

}  // namespace tools::detail
