#include "cap_triangulation.hpp"

#include <algorithm>
#include <deque>
#include <unordered_map>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include "tools/polygon2d.hpp"

namespace tools::detail {
namespace {

using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;

constexpr Index kNoId = ~Index(0);
constexpr int kUnset = -1;

struct VertexInfo {
  Index id = kNoId;
};
struct FaceInfo {
  int nesting = kUnset;
  int region = kUnset;
};

using Vb = CGAL::Triangulation_vertex_base_with_info_2<VertexInfo, Kernel>;
using Fbi = CGAL::Triangulation_face_base_with_info_2<FaceInfo, Kernel>;
using Fb = CGAL::Constrained_triangulation_face_base_2<Kernel, Fbi>;
using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
// Exact_predicates_tag: crossing constraints (self-intersecting input) are
// split at an approximate crossing point instead of throwing.
using Cdt = CGAL::Constrained_Delaunay_triangulation_2<Kernel, Tds, CGAL::Exact_predicates_tag>;

std::uint64_t edge_key(Index a, Index b) {
  if (a > b) std::swap(a, b);
  return (std::uint64_t(a) << 32) | b;
}

// Even/odd nesting: flood from the infinite face, one level deeper each time
// a constraint is crossed. Odd levels are inside.
void mark_nesting(Cdt& cdt) {
  for (auto f = cdt.all_faces_begin(); f != cdt.all_faces_end(); ++f) f->info().nesting = kUnset;
  std::deque<Cdt::Face_handle> next_level{cdt.infinite_face()};
  int level = 0;
  while (!next_level.empty()) {
    std::deque<Cdt::Face_handle> queue;
    queue.swap(next_level);
    for (auto& f : queue) f->info().nesting = f->info().nesting == kUnset ? level : f->info().nesting;
    while (!queue.empty()) {
      Cdt::Face_handle f = queue.front();
      queue.pop_front();
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = f->neighbor(i);
        if (n->info().nesting != kUnset) continue;
        if (cdt.is_constrained(Cdt::Edge(f, i))) {
          next_level.push_back(n);
        } else {
          n->info().nesting = level;
          queue.push_back(n);
        }
      }
    }
    // Faces reached across several constraints at once keep the first level.
    next_level.erase(std::remove_if(next_level.begin(), next_level.end(),
                                    [](const Cdt::Face_handle& f) { return f->info().nesting != kUnset; }),
                     next_level.end());
    ++level;
  }
}

bool inside(const Cdt& cdt, Cdt::Face_handle f) { return !cdt.is_infinite(f) && f->info().nesting % 2 == 1; }

bool has_repeated_vertex(std::vector<Index> v) {
  std::sort(v.begin(), v.end());
  return std::adjacent_find(v.begin(), v.end()) != v.end();
}

}  // namespace

// Winding number of the loop around q (Sunday's crossing rule).
int winding_number(const std::vector<Vec2>& loop, const Vec2& q) {
  int w = 0;
  for (std::size_t i = 0; i < loop.size(); ++i) {
    const Vec2& a = loop[i];
    const Vec2& b = loop[(i + 1) % loop.size()];
    const double side = (b.x - a.x) * (q.y - a.y) - (q.x - a.x) * (b.y - a.y);
    if (a.y <= q.y) {
      if (b.y > q.y && side > 0.0) ++w;
    } else if (b.y <= q.y && side < 0.0) {
      --w;
    }
  }
  return w;
}

CapFaces triangulate_caps(const std::vector<CapLoop>& loops, Index first_new_id) {
  CapFaces out;
  Cdt cdt;
  std::unordered_map<std::uint64_t, std::uint32_t> loop_of_edge;
  std::vector<std::vector<Cdt::Vertex_handle>> loop_handles(loops.size());
  for (std::uint32_t l = 0; l < loops.size(); ++l) {
    const CapLoop& loop = loops[l];
    std::vector<Cdt::Vertex_handle>& handles = loop_handles[l];
    handles.reserve(loop.vertices.size());
    for (std::size_t i = 0; i < loop.vertices.size(); ++i) {
      Cdt::Vertex_handle h = cdt.insert(Kernel::Point_2(loop.points[i].x, loop.points[i].y));
      // Coincident points of different loops (loops touching) share the first id.
      if (h->info().id == kNoId)
        h->info().id = loop.vertices[i];
      else if (h->info().id != loop.vertices[i])
        ++out.touching_points;
      handles.push_back(h);
    }
    for (std::size_t i = 0; i < handles.size(); ++i) {
      const auto& a = handles[i];
      const auto& b = handles[(i + 1) % handles.size()];
      if (a == b) continue;
      cdt.insert_constraint(a, b);
      loop_of_edge.emplace(edge_key(a->info().id, b->info().id), l);
    }
  }
  // A constraint that is no single edge now passes through another point.
  for (const auto& handles : loop_handles)
    for (std::size_t i = 0; i < handles.size(); ++i) {
      const auto& a = handles[i];
      const auto& b = handles[(i + 1) % handles.size()];
      if (a != b && !cdt.is_edge(a, b)) ++out.touching_points;
    }
  // Vertices the triangulation made where constraints cross.
  Index next_id = first_new_id;
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().id == kNoId) {
      v->info().id = next_id++;
      out.new_points.emplace_back(v->point().x(), v->point().y());
    }

  // Areas: faces connected across unconstrained edges. Each gets the winding
  // number of the oriented loops around it; nonzero means covered. For a
  // consistently oriented surface that is the even/odd nesting (a hole's loop
  // runs the other way), and it also caps overlapping parts as their union.
  std::vector<std::vector<Cdt::Face_handle>> regions;
  std::vector<int> region_winding;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().region != kUnset) continue;
    const int r = static_cast<int>(regions.size());
    regions.emplace_back();
    std::vector<Cdt::Face_handle> stack{f};
    f->info().region = r;
    bool unbounded = false;
    while (!stack.empty()) {
      Cdt::Face_handle g = stack.back();
      stack.pop_back();
      regions[r].push_back(g);
      for (int i = 0; i < 3; ++i) {
        Cdt::Face_handle n = g->neighbor(i);
        if (cdt.is_constrained(Cdt::Edge(g, i)) || n->info().region != kUnset) continue;
        if (cdt.is_infinite(n)) {
          unbounded = true;
          continue;
        }
        n->info().region = r;
        stack.push_back(n);
      }
    }
    int w = 0;
    if (!unbounded) {
      const Cdt::Face_handle sample = regions[r].front();
      const auto& p0 = sample->vertex(0)->point();
      const auto& p1 = sample->vertex(1)->point();
      const auto& p2 = sample->vertex(2)->point();
      const Vec2 centre((p0.x() + p1.x() + p2.x()) / 3.0, (p0.y() + p1.y() + p2.y()) / 3.0);
      for (const CapLoop& loop : loops) w += winding_number(loop.points, centre);
    }
    region_winding.push_back(w);
  }

  for (std::size_t r = 0; r < regions.size(); ++r) {
    if (region_winding[r] == 0) continue;
    ++out.regions;
    const auto& region = regions[r];
    // Which loops bound this region, seen through its constrained edges.
    std::vector<std::uint32_t> bounding;
    for (const auto& f : region)
      for (int i = 0; i < 3; ++i) {
        if (!cdt.is_constrained(Cdt::Edge(f, i))) continue;
        const Index a = f->vertex(Cdt::cw(i))->info().id, b = f->vertex(Cdt::ccw(i))->info().id;
        auto it = loop_of_edge.find(edge_key(a, b));
        const std::uint32_t l = it == loop_of_edge.end() ? ~0u : it->second;
        if (std::find(bounding.begin(), bounding.end(), l) == bounding.end()) bounding.push_back(l);
      }
    const std::uint32_t material_loop = bounding.empty() || bounding[0] == ~0u ? 0u : bounding[0];

    // A simple polygon without holes triangulates into exactly n - 2 triangles
    // with no added points; then the loop itself is the cap, kept as one face.
    const bool single_polygon = bounding.size() == 1 && bounding[0] != ~0u &&
                                region.size() + 2 == loops[bounding[0]].vertices.size() &&
                                !has_repeated_vertex(loops[bounding[0]].vertices);
    if (single_polygon) {
      const CapLoop& loop = loops[bounding[0]];
      out.corners.insert(out.corners.end(), loop.vertices.begin(), loop.vertices.end());
      out.face_start.push_back(static_cast<std::uint32_t>(out.corners.size()));
      out.face_loop.push_back(material_loop);
      continue;
    }
    // Triangles run the way the loops around them do: CGAL's faces are
    // counter-clockwise, which matches loops winding positively.
    const bool clockwise = region_winding[r] < 0;
    for (const auto& f : region) {
      const Index a = f->vertex(0)->info().id, b = f->vertex(1)->info().id, c = f->vertex(2)->info().id;
      if (clockwise)
        out.corners.insert(out.corners.end(), {a, c, b});
      else
        out.corners.insert(out.corners.end(), {a, b, c});
      out.face_start.push_back(static_cast<std::uint32_t>(out.corners.size()));
      out.face_loop.push_back(material_loop);
    }
  }
  return out;
}

std::vector<std::array<std::uint32_t, 3>> triangulate_polygon(const std::vector<Vec2>& points) {
  std::vector<std::array<std::uint32_t, 3>> out;
  Cdt cdt;
  std::vector<Cdt::Vertex_handle> handles;
  for (std::uint32_t i = 0; i < points.size(); ++i) {
    Cdt::Vertex_handle h = cdt.insert(Kernel::Point_2(points[i].x, points[i].y));
    if (h->info().id != kNoId) return {};  // repeated point: not simple
    h->info().id = i;
    handles.push_back(h);
  }
  for (std::size_t i = 0; i < handles.size(); ++i) cdt.insert_constraint(handles[i], handles[(i + 1) % handles.size()]);
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().id == kNoId) return {};  // edges cross: not simple
  mark_nesting(cdt);
  const bool ccw = signed_area(points) > 0.0;
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (!inside(cdt, f)) continue;
    const std::uint32_t a = f->vertex(0)->info().id, b = f->vertex(1)->info().id, c = f->vertex(2)->info().id;
    // Keep the polygon's own winding, so pieces keep the face's orientation.
    if (ccw)
      out.push_back({a, b, c});
    else
      out.push_back({a, c, b});
  }
  if (out.size() + 2 != points.size()) return {};
  return out;
}

}  // namespace tools::detail
