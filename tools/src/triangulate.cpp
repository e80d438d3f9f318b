#include "tools/triangulate.hpp"

#include <cmath>
#include <cstdlib>

#include <glm/geometric.hpp>

namespace tools {
namespace {

using Index = PolygonMesh::Index;

double orient(const Vec2& a, const Vec2& b, const Vec2& c) {
  return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
}

// Scratch space for one non-convex face, kept across faces so that the
// common case allocates nothing.
struct EarClipper {
  std::vector<Vec2> pts;
  std::vector<std::uint32_t> prev, next;

  // b lies on the segment a-c (collinear and between): removing b leaves the
  // outline unchanged, so clipping it is always safe.
  static bool between(const Vec2& a, const Vec2& b, const Vec2& c) {
    if (orient(a, b, c) != 0.0) return false;
    return glm::dot(b - a, c - b) >= 0.0;
  }

  // Is corner `cur` an ear at this strictness?
  //  0: strictly convex, no other corner inside or on the triangle (corners
  //     at the same position as a triangle corner do not count: they are
  //     touching points of the outline, not obstacles); or a corner that
  //     repeats a neighbour or sits on the straight line between them.
  //  1: strictly convex, no other corner strictly inside.
  //  2: not reflex (collinear spikes too), no other corner strictly inside.
  bool is_ear(std::uint32_t cur, int level) const {
    const std::uint32_t p = prev[cur], n = next[cur];
    const Vec2 &a = pts[p], &b = pts[cur], &c = pts[n];
    const double turn = orient(a, b, c);
    if (level == 0 && between(a, b, c)) return true;
    if (turn < 0.0 || (turn == 0.0 && level < 2)) return false;
    if (turn == 0.0) return true;  // nothing can be strictly inside a zero-area triangle
    const Vec2 lo = glm::min(a, glm::min(b, c)), hi = glm::max(a, glm::max(b, c));
    for (std::uint32_t q = next[n]; q != p; q = next[q]) {
      const Vec2& x = pts[q];
      if (x.x < lo.x || x.x > hi.x || x.y < lo.y || x.y > hi.y) continue;  // cheap reject, most corners
      if (level == 0 && (x == a || x == b || x == c)) continue;
      const double o1 = orient(a, b, x), o2 = orient(b, c, x), o3 = orient(c, a, x);
      if (level == 0 ? (o1 >= 0.0 && o2 >= 0.0 && o3 >= 0.0) : (o1 > 0.0 && o2 > 0.0 && o3 > 0.0)) return false;
    }
    return true;
  }

  // Clips ears off the polygon pts[0..n) (counter-clockwise); returns false
  // when it had to fan a remainder that had no ear.
  bool run(std::span<const Index> face, Index f, Triangulation& out) {
    const auto n = static_cast<std::uint32_t>(face.size());
    prev.resize(n);
    next.resize(n);
    for (std::uint32_t i = 0; i < n; ++i) {
      prev[i] = (i + n - 1) % n;
      next[i] = (i + 1) % n;
    }
    auto emit = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
      out.triangles.push_back({face[a], face[b], face[c]});
      out.triangle_face.push_back(f);
    };
    std::uint32_t remaining = n;
    std::uint32_t cur = 0;
    int level = 0;
    while (remaining > 3) {
      std::uint32_t tried = 0;
      while (tried < remaining && !is_ear(cur, level)) {
        cur = next[cur];
        ++tried;
      }
      if (tried == remaining) {
        if (++level <= 2) continue;
        // No ear at all: the outline crosses itself. Fan what is left.
        const std::uint32_t hub = cur;
        for (std::uint32_t v = next[hub]; next[v] != hub; v = next[v]) emit(hub, v, next[v]);
        return false;
      }
      emit(prev[cur], cur, next[cur]);
      const std::uint32_t p = prev[cur], nx = next[cur];
      next[p] = nx;
      prev[nx] = p;
      --remaining;
      // Continue next to the cut: the neighbours are the corners whose ear
      // status just changed.
      cur = p;
      level = 0;
    }
    emit(prev[cur], cur, next[cur]);
    return true;
  }
};

}  // namespace

Triangulation triangulate(const PolygonMesh& mesh) {
  Triangulation out;
  out.triangles.reserve(mesh.triangle_count());
  out.triangle_face.reserve(mesh.triangle_count());
  EarClipper clipper;

  for (Index f = 0; f < mesh.face_count(); ++f) {
    const auto face = mesh.face(f);
    const std::size_t n = face.size();
    auto emit = [&](Index a, Index b, Index c) {
      out.triangles.push_back({a, b, c});
      out.triangle_face.push_back(f);
    };
    if (n == 3) {
      emit(face[0], face[1], face[2]);
      continue;
    }
    if (n == 4) {
      // A quad has at most one reflex corner; the diagonal from it (or to
      // it) is the one whose two triangles both face along the quad normal.
      const Vec3 &a = mesh.position(face[0]), &b = mesh.position(face[1]), &c = mesh.position(face[2]),
                 &d = mesh.position(face[3]);
      const Vec3 normal = glm::cross(c - a, d - b);  // the Newell vector of a quad
      const bool ac_ok = glm::dot(glm::cross(b - a, c - a), normal) >= 0.0 &&
                         glm::dot(glm::cross(c - a, d - a), normal) >= 0.0;
      if (ac_ok) {
        emit(face[0], face[1], face[2]);
        emit(face[0], face[2], face[3]);
      } else {
        emit(face[1], face[2], face[3]);
        emit(face[1], face[3], face[0]);
      }
      continue;
    }

    const Vec3 normal = newell_vector(mesh, f);
    const double len = glm::length(normal);
    auto fan = [&] {
      for (std::size_t i = 1; i + 1 < n; ++i) emit(face[0], face[i], face[i + 1]);
    };
    if (!(len > 0.0) || !std::isfinite(len)) {
      ++out.degenerate_faces;
      fan();
      continue;
    }

    // If every fan triangle from the first corner faces along the normal,
    // the corners are in angular order around it and the fan covers the face
    // exactly: true for every convex face and many others.
    const Vec3 origin = mesh.position(face[0]);
    bool fan_ok = true;
    for (std::size_t i = 1; i + 1 < n && fan_ok; ++i) {
      const Vec3 e1 = mesh.position(face[i]) - origin, e2 = mesh.position(face[i + 1]) - origin;
      fan_ok = glm::dot(glm::cross(e1, e2), normal) >= 0.0;
    }
    if (fan_ok) {
      fan();
      continue;
    }

    // Project along the dominant normal axis, choosing the two remaining
    // axes in the order that makes the outline counter-clockwise.
    const Vec3 an = glm::abs(normal);
    int u = 0, v = 1;
    if (an.x >= an.y && an.x >= an.z) {
      u = 1, v = 2;
      if (normal.x < 0) std::swap(u, v);
    } else if (an.y >= an.z) {
      u = 2, v = 0;
      if (normal.y < 0) std::swap(u, v);
    } else {
      if (normal.z < 0) std::swap(u, v);
    }
    clipper.pts.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      const Vec3 p = mesh.position(face[i]) - origin;
      clipper.pts[i] = Vec2(p[u], p[v]);
    }
    if (!clipper.run(face, f, out)) ++out.fan_fallbacks;
  }
  return out;
}

}  // namespace tools
