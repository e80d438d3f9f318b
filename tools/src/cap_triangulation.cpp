#include "cap_triangulation.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <deque>

#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/intersections.h>
#include <glm/common.hpp>
#include <glm/vector_relational.hpp>

#include "flat_key_map.hpp"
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

bool has_repeated_vertex(std::span<const Index> v) {
  if (v.size() <= 32) {  // the usual loop: comparing pairs beats copying and sorting
    for (std::size_t i = 0; i < v.size(); ++i)
      for (std::size_t j = i + 1; j < v.size(); ++j)
        if (v[i] == v[j]) return true;
    return false;
  }
  std::vector<Index> sorted(v.begin(), v.end());
  std::sort(sorted.begin(), sorted.end());
  return std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end();
}

}  // namespace

// Winding number of the loop around q (Sunday's crossing rule).
int winding_number(std::span<const Vec2> loop, const Vec2& q) {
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

namespace {

// Loops whose bounding boxes overlap, transitively (closed boxes: loops that
// touch share a group). Loops in different groups cannot touch, cross or
// nest, so each group is capped on its own.
struct LoopGroups {
  std::pmr::vector<std::uint32_t> start, loops;  // group g: loops[start[g], start[g + 1])
  [[nodiscard]] std::size_t size() const { return start.size() - 1; }
  [[nodiscard]] std::span<const std::uint32_t> operator[](std::size_t g) const {
    return {loops.data() + start[g], start[g + 1] - start[g]};
  }
};

LoopGroups overlapping_groups(std::span<const CapLoop> loops, std::pmr::memory_resource* scratch) {
  struct Box {
    Vec2 min{1e300}, max{-1e300};
  };
  const auto n = static_cast<std::uint32_t>(loops.size());
  if (n == 1)  // the usual cut: one loop, one group
    return {std::pmr::vector<std::uint32_t>({0u, 1u}, scratch), std::pmr::vector<std::uint32_t>(1, 0u, scratch)};
  std::pmr::vector<Box> boxes(n, scratch);
  for (std::uint32_t l = 0; l < n; ++l)
    for (const Vec2& p : loops[l].points) boxes[l].min = glm::min(boxes[l].min, p), boxes[l].max = glm::max(boxes[l].max, p);
  std::pmr::vector<std::uint32_t> parent(n, scratch), by_min_x(n, scratch);
  for (std::uint32_t l = 0; l < n; ++l) parent[l] = by_min_x[l] = l;
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) x = parent[x] = parent[parent[x]];
    return x;
  };
  std::sort(by_min_x.begin(), by_min_x.end(), [&](auto a, auto b) { return boxes[a].min.x < boxes[b].min.x; });
  // Sweep along x; `active` holds the boxes the sweep line is still inside.
  std::pmr::vector<std::uint32_t> active(scratch);
  for (std::uint32_t l : by_min_x) {
    const Box& b = boxes[l];
    std::erase_if(active, [&](std::uint32_t a) { return boxes[a].max.x < b.min.x; });
    for (std::uint32_t a : active)
      if (boxes[a].min.y <= b.max.y && b.min.y <= boxes[a].max.y) parent[find(a)] = find(l);
    active.push_back(l);
  }
  // Groups numbered in order of their first loop, loops ascending within each.
  std::pmr::vector<std::uint32_t> group_of_root(n, ~0u, scratch), group(n, scratch);
  std::uint32_t groups = 0;
  for (std::uint32_t l = 0; l < n; ++l) {
    std::uint32_t& g = group_of_root[find(l)];
    if (g == ~0u) g = groups++;
    group[l] = g;
  }
  LoopGroups out{std::pmr::vector<std::uint32_t>(groups + 1, 0, scratch), std::pmr::vector<std::uint32_t>(n, scratch)};
  for (std::uint32_t l = 0; l < n; ++l) ++out.start[group[l] + 1];
  for (std::uint32_t g = 0; g < groups; ++g) out.start[g + 1] += out.start[g];
  std::pmr::vector<std::uint32_t> fill(out.start.begin(), out.start.end() - 1, scratch);
  for (std::uint32_t l = 0; l < n; ++l) out.loops[fill[group[l]]++] = l;
  return out;
}

// Whether two edges of a loop that share no point meet (exact predicates).
// Edge i runs from point i to point i + 1.
bool edges_meet(std::span<const Vec2> p, std::size_t i, std::size_t j) {
  const std::size_t n = p.size();
  const auto at = [&](std::size_t k) { return Kernel::Point_2(p[k % n].x, p[k % n].y); };
  // Disjoint bounding boxes (exact comparisons) settle almost every pair of
  // a loop without the predicate.
  const Vec2 &a0 = p[i], &a1 = p[(i + 1) % n], &b0 = p[j], &b1 = p[(j + 1) % n];
  if (std::max(a0.x, a1.x) < std::min(b0.x, b1.x) || std::max(b0.x, b1.x) < std::min(a0.x, a1.x) ||
      std::max(a0.y, a1.y) < std::min(b0.y, b1.y) || std::max(b0.y, b1.y) < std::min(a0.y, a1.y))
    return false;
  return CGAL::do_intersect(Kernel::Segment_2(at(i), at(i + 1)), Kernel::Segment_2(at(j), at(j + 1)));
}

// How an outline goes on at corner b, coming from a and leaving for c (exact).
enum class Corner { turns, straight, folds };
Corner corner_at(const Vec2& a, const Vec2& b, const Vec2& c) {
  // A turn the rounded determinant shows beyond its error bound (Shewchuk's
  // orient2d bound, with margin) needs no exact predicate.
  const double left = (a.x - c.x) * (b.y - c.y), right = (a.y - c.y) * (b.x - c.x);
  if (std::abs(left - right) > 1e-15 * (std::abs(left) + std::abs(right))) return Corner::turns;
  // Corners on one axis-parallel line (walls cut square, the usual case) are
  // collinear for certain, and comparisons order them exactly.
  const bool along_x = a.y == b.y && b.y == c.y, along_y = a.x == b.x && b.x == c.x;
  if (along_x || along_y) {
    const double pa = along_x ? a.x : a.y, pb = along_x ? b.x : b.y, pc = along_x ? c.x : c.y;
    return (pa < pb && pb < pc) || (pc < pb && pb < pa) ? Corner::straight : Corner::folds;
  }
  const Kernel::Point_2 pa(a.x, a.y), pb(b.x, b.y), pc(c.x, c.y);
  // orientation() rather than collinear(): it has the fast static filter.
  if (CGAL::orientation(pa, pb, pc) != CGAL::COLLINEAR) return Corner::turns;
  return CGAL::collinear_are_strictly_ordered_along_line(pa, pb, pc) ? Corner::straight : Corner::folds;
}

enum class Outline {
  simple,
  folded,      ///< at some corner the outline runs straight back (or an edge has no length)
  not_simple,  ///< edges that share no corner meet, or the test gave up
};

// Whether the outline is certainly simple: consecutive edges meet only at
// their shared corner, no other two edges meet. Fold-backs are looked for
// first, as the caller may still accept them. Edges are bucketed in a
// uniform grid so the test is about linear for the loops a cut makes; an
// outline whose edges would fill the grid too densely is reported not
// simple, and the caller takes the general path, which is always right.
Outline classify_outline(std::span<const Vec2> p) {
  const std::size_t n = p.size();
  if (n < 3) return Outline::not_simple;
  for (std::size_t i = 0; i < n; ++i)
    if (corner_at(p[i], p[i + 1 < n ? i + 1 : 0], p[i + 2 < n ? i + 2 : i + 2 - n]) == Corner::folds)
      return Outline::folded;
  const auto adjacent = [n](std::size_t i, std::size_t j) {  // i < j
    return j == i + 1 || (i == 0 && j == n - 1);
  };
  if (n <= 24) {
    // All pairs, the edges' boxes compared here so that only overlapping
    // pairs pay for the call.
    Vec2 lo[24], hi[24];
    for (std::size_t i = 0; i < n; ++i) {
      const Vec2 &a = p[i], &b = p[i + 1 < n ? i + 1 : 0];
      lo[i] = glm::min(a, b);
      hi[i] = glm::max(a, b);
    }
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = i + 2; j < n; ++j) {
        if (adjacent(i, j) || hi[i].x < lo[j].x || hi[j].x < lo[i].x || hi[i].y < lo[j].y || hi[j].y < lo[i].y) continue;
        if (edges_meet(p, i, j)) return Outline::not_simple;
      }
    return Outline::simple;
  }
  Vec2 lo(1e300), hi(-1e300);
  for (const Vec2& q : p) lo = glm::min(lo, q), hi = glm::max(hi, q);
  const auto cells = static_cast<std::size_t>(std::ceil(std::sqrt(static_cast<double>(n))));
  const Vec2 size = hi - lo;
  if (!(size.x > 0.0) || !(size.y > 0.0) || !std::isfinite(size.x + size.y)) return Outline::not_simple;
  const Vec2 scale = Vec2(static_cast<double>(cells)) / size;
  auto cell_range = [&](std::size_t i, std::size_t& x0, std::size_t& x1, std::size_t& y0, std::size_t& y1) {
    const Vec2 a = (glm::min(p[i], p[(i + 1) % n]) - lo) * scale, b = (glm::max(p[i], p[(i + 1) % n]) - lo) * scale;
    x0 = std::min(cells - 1, static_cast<std::size_t>(a.x)), x1 = std::min(cells - 1, static_cast<std::size_t>(b.x));
    y0 = std::min(cells - 1, static_cast<std::size_t>(a.y)), y1 = std::min(cells - 1, static_cast<std::size_t>(b.y));
  };
  // Counting sort of (cell, edge) entries into compressed rows.
  std::vector<std::uint32_t> start(cells * cells + 1, 0);
  std::size_t entries = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t x0, x1, y0, y1;
    cell_range(i, x0, x1, y0, y1);
    entries += (x1 - x0 + 1) * (y1 - y0 + 1);
    if (entries > 8 * n) return Outline::not_simple;  // long edges across the grid: leave it to the general path
    for (std::size_t y = y0; y <= y1; ++y)
      for (std::size_t x = x0; x <= x1; ++x) ++start[y * cells + x + 1];
  }
  for (std::size_t c = 0; c < cells * cells; ++c) start[c + 1] += start[c];
  std::vector<std::uint32_t> edge(entries), fill(start.begin(), start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t x0, x1, y0, y1;
    cell_range(i, x0, x1, y0, y1);
    for (std::size_t y = y0; y <= y1; ++y)
      for (std::size_t x = x0; x <= x1; ++x) edge[fill[y * cells + x]++] = static_cast<std::uint32_t>(i);
  }
  for (std::size_t c = 0; c < cells * cells; ++c)
    for (std::uint32_t a = start[c]; a < start[c + 1]; ++a)
      for (std::uint32_t b = a + 1; b < start[c + 1]; ++b) {
        const std::uint32_t i = std::min(edge[a], edge[b]), j = std::max(edge[a], edge[b]);
        if (!adjacent(i, j) && edges_meet(p, i, j)) return Outline::not_simple;
      }
  return Outline::simple;
}

// Unwelded input leaves two flaws in a loop that enclose no area: corners
// at one place (a zero-length edge), and a corner a hair past its neighbour
// on the same line, where the loop runs out and straight back (a spike of no
// width). An outline whose only flaws are these is weakly simple: with them
// taken out it is simple, and no spike meets the rest. The cap then is the
// loop with every corner kept, so it shares each of the walls' edges exactly.
bool is_weakly_simple_outline(std::span<const Vec2> p, std::pmr::memory_resource* scratch) {
  std::pmr::vector<Vec2> d(scratch);  // corners, repeats taken as one
  d.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    if (p[i] != p[(i + 1) % p.size()]) d.push_back(p[i]);
  const std::size_t m = d.size();
  if (m < 3) return false;
  struct Spike {
    Kernel::Point_2 base, tip;
  };
  std::pmr::vector<Spike> spikes(scratch);
  std::pmr::vector<std::uint8_t> is_spike(m, 0, scratch);
  for (std::size_t i = 0; i < m; ++i) {
    const Vec2 &a = d[(i + m - 1) % m], &b = d[i], &c = d[(i + 1) % m];
    if (corner_at(a, b, c) != Corner::folds) continue;
    if (a == c || (i > 0 && is_spike[i - 1]) || (i == m - 1 && is_spike[0])) return false;  // folds more than once
    is_spike[i] = 1;
    // The spike runs from the nearer neighbour (collinear points: ordered by
    // the coordinate in which they differ).
    const bool by_x = b.x != c.x;
    const double pa = by_x ? a.x : a.y, pb = by_x ? b.x : b.y, pc = by_x ? c.x : c.y;
    const bool a_between = (pb < pa && pa < pc) || (pc < pa && pa < pb);
    const Vec2& base = a_between ? a : c;
    spikes.push_back({Kernel::Point_2(base.x, base.y), Kernel::Point_2(b.x, b.y)});
  }
  std::pmr::vector<Vec2> rest(scratch);
  rest.reserve(m - spikes.size());
  for (std::size_t i = 0; i < m; ++i)
    if (!is_spike[i]) rest.push_back(d[i]);
  if (classify_outline(rest) != Outline::simple) return false;
  for (std::size_t s = 0; s < spikes.size(); ++s) {
    const Kernel::Segment_2 spike(spikes[s].base, spikes[s].tip);
    for (std::size_t i = 0; i < rest.size(); ++i) {
      const Kernel::Point_2 e0(rest[i].x, rest[i].y), e1(rest[(i + 1) % rest.size()].x, rest[(i + 1) % rest.size()].y);
      if (e0 == spike.source() || e1 == spike.source()) {
        // An edge from the base meets the spike only there, unless it runs along it.
        const Kernel::Point_2& other = e0 == spike.source() ? e1 : e0;
        if (CGAL::orientation(other, spike.source(), spike.target()) == CGAL::COLLINEAR &&
            !CGAL::collinear_are_strictly_ordered_along_line(other, spike.source(), spike.target()))
          return false;
      } else if (CGAL::do_intersect(spike, Kernel::Segment_2(e0, e1))) {
        return false;
      }
    }
    for (std::size_t t = s + 1; t < spikes.size(); ++t)
      if (CGAL::do_intersect(spike, Kernel::Segment_2(spikes[t].base, spikes[t].tip))) return false;
  }
  return true;
}

// True only when the loop is certainly (weakly) simple, so that it can be its
// own cap as one polygon: no vertex twice, and the outline simple but for the
// flaws above.
bool is_simple_loop(const CapLoop& loop, std::pmr::memory_resource* scratch) {
  assert(!loop.distinct_vertices || !has_repeated_vertex(loop.vertices));  // the caller's promise (debug builds)
  if (loop.points.size() < 3 || (!loop.distinct_vertices && has_repeated_vertex(loop.vertices))) return false;
  switch (classify_outline(loop.points)) {
    case Outline::simple: return true;
    case Outline::folded: return is_weakly_simple_outline(loop.points, scratch);
    case Outline::not_simple: return false;
  }
  return false;
}

// A group's loops as constraints of one triangulation: each loop edge a
// constraint, coincident points of different loops one vertex (the first
// loop's id). Counts in `out` the points where loops touch.
struct ConstrainedLoops {
  explicit ConstrainedLoops(std::size_t points) : loop_of_edge(points) {}
  Cdt cdt;
  FlatKeyMap<std::uint32_t> loop_of_edge;                  // edge_key of ids -> loop
  std::vector<std::vector<Cdt::Vertex_handle>> handles;  // by position in group
};

void insert_loops(std::span<const CapLoop> loops, std::span<const std::uint32_t> group, ConstrainedLoops& c,
                  CapFaces& out) {
  Cdt& cdt = c.cdt;
  c.handles.resize(group.size());
  for (std::size_t g = 0; g < group.size(); ++g) {
    const std::uint32_t l = group[g];
    const CapLoop& loop = loops[l];
    std::vector<Cdt::Vertex_handle>& handles = c.handles[g];
    handles.reserve(loop.vertices.size());
    for (std::size_t i = 0; i < loop.vertices.size(); ++i) {
      // Located from the previous point of the loop, its neighbour: a short
      // walk instead of one across the triangulation.
      const Cdt::Face_handle hint = handles.empty() ? Cdt::Face_handle() : handles.back()->face();
      Cdt::Vertex_handle h = cdt.insert(Kernel::Point_2(loop.points[i].x, loop.points[i].y), hint);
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
      c.loop_of_edge.try_emplace(edge_key(a->info().id, b->info().id), l);
    }
  }
  // A constraint that is no single edge now passes through another point.
  for (const auto& handles : c.handles)
    for (std::size_t i = 0; i < handles.size(); ++i) {
      const auto& a = handles[i];
      const auto& b = handles[(i + 1) % handles.size()];
      if (a != b && !cdt.is_edge(a, b)) ++out.touching_points;
    }
}

// Ids for the vertices the triangulation made where constraints cross.
void number_crossings(Cdt& cdt, Index& next_id, CapFaces& out) {
  for (auto v = cdt.finite_vertices_begin(); v != cdt.finite_vertices_end(); ++v)
    if (v->info().id == kNoId) {
      v->info().id = next_id++;
      out.new_points.emplace_back(v->point().x(), v->point().y());
    }
}

// Areas: faces connected across unconstrained edges. Each gets the winding
// number of the oriented loops around it; nonzero means covered. For a
// consistently oriented surface that is the even/odd nesting (a hole's loop
// runs the other way), and it also caps overlapping parts as their union.
struct CapAreas {
  std::vector<std::vector<Cdt::Face_handle>> faces;
  std::vector<int> winding;
};

CapAreas find_areas(Cdt& cdt, std::span<const CapLoop> loops, std::span<const std::uint32_t> group) {
  CapAreas areas;
  auto& regions = areas.faces;
  std::vector<Vec2> loop_lo(group.size(), Vec2(1e300)), loop_hi(group.size(), Vec2(-1e300));
  for (std::size_t g = 0; g < group.size(); ++g)
    for (const Vec2& q : loops[group[g]].points) loop_lo[g] = glm::min(loop_lo[g], q), loop_hi[g] = glm::max(loop_hi[g], q);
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
      // A loop winds around nothing outside its box: most loops of a large
      // group are skipped there (a group of many loops has many regions).
      for (std::size_t g = 0; g < group.size(); ++g)
        if (glm::all(glm::lessThanEqual(loop_lo[g], centre)) && glm::all(glm::lessThanEqual(centre, loop_hi[g])))
          w += winding_number(loops[group[g]].points, centre);
    }
    areas.winding.push_back(w);
  }
  return areas;
}

// One covered area's cap faces: the loop itself, as one face, where a single
// simple loop bounds it; else its triangles, wound as the loops around it.
void add_area_faces(const Cdt& cdt, std::span<const CapLoop> loops, const FlatKeyMap<std::uint32_t>& loop_of_edge,
                    const std::vector<Cdt::Face_handle>& region, int winding, CapFaces& out) {
  // Which loops bound this region, seen through its constrained edges.
  std::vector<std::uint32_t> bounding;
  for (const auto& f : region)
    for (int i = 0; i < 3; ++i) {
      if (!cdt.is_constrained(Cdt::Edge(f, i))) continue;
      const Index a = f->vertex(Cdt::cw(i))->info().id, b = f->vertex(Cdt::ccw(i))->info().id;
      const std::uint32_t* found = loop_of_edge.find(edge_key(a, b));
      const std::uint32_t l = found ? *found : ~0u;
      if (std::find(bounding.begin(), bounding.end(), l) == bounding.end()) bounding.push_back(l);
    }
  const std::uint32_t material_loop = bounding.empty() || bounding[0] == ~0u ? 0u : bounding[0];

  // A simple polygon without holes triangulates into exactly n - 2 triangles
  // with no added points; then the loop itself is the cap, kept as one face.
  const bool single_polygon = bounding.size() == 1 && bounding[0] != ~0u &&
                              region.size() + 2 == loops[bounding[0]].vertices.size() &&
                              (loops[bounding[0]].distinct_vertices || !has_repeated_vertex(loops[bounding[0]].vertices));
  if (single_polygon) {
    const CapLoop& loop = loops[bounding[0]];
    out.corners.insert(out.corners.end(), loop.vertices.begin(), loop.vertices.end());
    out.face_start.push_back(static_cast<std::uint32_t>(out.corners.size()));
    out.face_loop.push_back(material_loop);
    return;
  }
  // Triangles run the way the loops around them do: CGAL's faces are
  // counter-clockwise, which matches loops winding positively.
  const bool clockwise = winding < 0;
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

// The general case for loops that may touch, cross or nest: one constrained
// triangulation of all of them, regions by flood fill, winding per region.
void triangulate_group(std::span<const CapLoop> loops, std::span<const std::uint32_t> group, Index& next_id,
                       CapFaces& out) {
  std::size_t group_points = 0;
  for (std::uint32_t l : group) group_points += loops[l].vertices.size();
  ConstrainedLoops constrained(group_points);
  insert_loops(loops, group, constrained, out);
  number_crossings(constrained.cdt, next_id, out);
  const CapAreas areas = find_areas(constrained.cdt, loops, group);
  for (std::size_t r = 0; r < areas.faces.size(); ++r) {
    if (areas.winding[r] == 0) continue;
    ++out.regions;
    add_area_faces(constrained.cdt, loops, constrained.loop_of_edge, areas.faces[r], areas.winding[r], out);
  }
}

}  // namespace

CapFaces triangulate_caps(std::span<const CapLoop> loops, Index first_new_id, std::pmr::memory_resource* scratch) {
  CapFaces out(scratch);
  Index next_id = first_new_id;
  const LoopGroups groups = overlapping_groups(loops, scratch);
  for (std::size_t g = 0; g < groups.size(); ++g) {
    const std::span<const std::uint32_t> group = groups[g];
    // A loop alone in its part of the plane encloses one region, wound
    // around once: when it is simple, it is the cap as it stands.
    if (group.size() == 1 && is_simple_loop(loops[group[0]], scratch)) {
      const CapLoop& loop = loops[group[0]];
      out.corners.insert(out.corners.end(), loop.vertices.begin(), loop.vertices.end());
      out.face_start.push_back(static_cast<std::uint32_t>(out.corners.size()));
      out.face_loop.push_back(group[0]);
      ++out.regions;
      continue;
    }
    triangulate_group(loops, group, next_id, out);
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
