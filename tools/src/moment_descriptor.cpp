#include "tools/moment_descriptor.hpp"

#include <algorithm>
#include <cmath>

#include <glm/geometric.hpp>
#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

namespace tools {
namespace {

// Cyclic Jacobi on a symmetric 3x3: eigenvalues in `values`, eigenvectors as
// the columns of `vectors`. Deterministic and exact to rounding for these sizes.
void symmetric_eigen(const glm::dmat3& m, Vec3& values, glm::dmat3& vectors) {
  double a[3][3];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) a[i][j] = m[j][i];
  double v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  for (int sweep = 0; sweep < 50; ++sweep) {
    const double off = a[0][1] * a[0][1] + a[0][2] * a[0][2] + a[1][2] * a[1][2];
    const double diag = a[0][0] * a[0][0] + a[1][1] * a[1][1] + a[2][2] * a[2][2];
    if (off <= 1e-30 * diag || off == 0.0) break;
    for (int p = 0; p < 2; ++p)
      for (int q = p + 1; q < 3; ++q) {
        if (a[p][q] == 0.0) continue;
        const double theta = (a[q][q] - a[p][p]) / (2.0 * a[p][q]);
        const double t = (theta >= 0 ? 1.0 : -1.0) / (std::abs(theta) + std::sqrt(theta * theta + 1.0));
        const double c = 1.0 / std::sqrt(t * t + 1.0), s = t * c;
        for (int k = 0; k < 3; ++k) {
          const double akp = a[k][p], akq = a[k][q];
          a[k][p] = c * akp - s * akq;
          a[k][q] = s * akp + c * akq;
        }
        for (int k = 0; k < 3; ++k) {
          const double apk = a[p][k], aqk = a[q][k];
          a[p][k] = c * apk - s * aqk;
          a[q][k] = s * apk + c * aqk;
        }
        for (int k = 0; k < 3; ++k) {
          const double vkp = v[k][p], vkq = v[k][q];
          v[k][p] = c * vkp - s * vkq;
          v[k][q] = s * vkp + c * vkq;
        }
      }
  }
  for (int i = 0; i < 3; ++i) {
    values[i] = a[i][i];
    vectors[i] = Vec3(v[0][i], v[1][i], v[2][i]);
  }
}

double third_moment(std::span<const Vec3> points, const Vec3& centre, const Vec3& axis) {
  double s = 0.0;
  for (const Vec3& p : points) {
    const double t = glm::dot(p - centre, axis);
    s += t * t * t;
  }
  return s / double(points.size());
}

// Turn about canonical axis `axis` by quarter turns `quarters`, as the matrix
// acting on canonical coordinates.
glm::dmat3 canonical_turn(int axis, int quarters) {
  const double angles[4][2] = {{1, 0}, {0, 1}, {-1, 0}, {0, -1}};  // cos, sin
  const double c = angles[quarters & 3][0], s = angles[quarters & 3][1];
  glm::dmat3 r(1.0);
  const int u = (axis + 1) % 3, w = (axis + 2) % 3;
  r[u][u] = c;
  r[u][w] = s;
  r[w][u] = -s;
  r[w][w] = c;
  return r;
}

}  // namespace

Vec3 PatchFrame::to_canonical(const Vec3& p) const { return (glm::transpose(axes) * (p - centre)) / scale; }
Vec3 PatchFrame::from_canonical(const Vec3& q) const { return centre + axes * (q * scale); }

bool canonical_frame(std::span<const Vec3> points, FrameMode mode, PatchFrame& frame, const FrameTolerances& tol) {
  if (points.size() < 4) return false;
  Vec3 centre(0.0);
  for (const Vec3& p : points) centre += p;
  centre /= double(points.size());
  glm::dmat3 cov(0.0);
  for (const Vec3& p : points) {
    const Vec3 d = p - centre;
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) cov[j][i] += d[i] * d[j];
  }
  cov /= double(points.size());

  PatchFrame out;
  out.centre = centre;
  if (mode == FrameMode::free) {
    Vec3 values;
    glm::dmat3 vectors;
    symmetric_eigen(cov, values, vectors);
    int order[3] = {0, 1, 2};
    std::sort(order, order + 3, [&](int a, int b) { return values[a] > values[b]; });
    const double l0 = std::max(values[order[0]], 0.0), l1 = std::max(values[order[1]], 0.0);
    if (!(l0 > 0.0)) return false;
    Vec3 e0 = glm::normalize(vectors[order[0]]), e1 = glm::normalize(vectors[order[1]]);
    const double sd = std::sqrt(l0);
    const double s0 = third_moment(points, centre, e0), s1 = third_moment(points, centre, e1);
    if (s0 < 0) e0 = -e0;
    if (s1 < 0) e1 = -e1;
    if (std::abs(s0) < tol.min_skewness * sd * sd * sd) out.ambiguity |= kAmbiguousSign0;
    const double sd1 = std::sqrt(l1);
    if (!(sd1 > 0.0) || std::abs(s1) < tol.min_skewness * sd1 * sd1 * sd1) out.ambiguity |= kAmbiguousSign1;
    if ((l0 - l1) < tol.min_anisotropy * (l0 + l1)) out.ambiguity |= kAmbiguousSwap;
    out.axes = glm::dmat3(e0, e1, glm::normalize(glm::cross(e0, e1)));
    out.scale = sd;
  } else {
    // 2D PCA of the (x, z) covariance; y stays vertical.
    const double xx = cov[0][0], zz = cov[2][2], xz = cov[2][0], yy = cov[1][1];
    const double mean = 0.5 * (xx + zz), diff = 0.5 * (xx - zz);
    const double rad = std::sqrt(diff * diff + xz * xz);
    const double l0 = mean + rad, l1 = std::max(mean - rad, 0.0);
    const double angle = 0.5 * std::atan2(2.0 * xz, xx - zz);
    Vec3 e0(std::cos(angle), 0.0, std::sin(angle));
    const double scale2 = std::max(l0, yy);
    if (!(scale2 > 0.0)) return false;
    if (l0 > 0.0) {
      const double s0 = third_moment(points, centre, e0);
      if (s0 < 0) e0 = -e0;
      const double sd = std::sqrt(l0);
      if (std::abs(s0) < tol.min_skewness * sd * sd * sd) out.ambiguity |= kAmbiguousSign0;
    } else {
      out.ambiguity |= kAmbiguousSign0;
    }
    if ((l0 - l1) < tol.min_anisotropy * (l0 + l1) || !(l0 > 0.0)) out.ambiguity |= kAmbiguousSwap;
    const Vec3 up(0.0, 1.0, 0.0);
    out.axes = glm::dmat3(e0, up, glm::cross(e0, up));
    out.scale = std::sqrt(scale2);
  }
  frame = out;
  return true;
}

std::vector<PatchFrame> frame_variants(const PatchFrame& frame, FrameMode mode) {
  // Turns in canonical coordinates; axes' = axes * turn keeps the frame proper.
  std::vector<glm::dmat3> turns{glm::dmat3(1.0)};
  const bool swap = frame.ambiguity & kAmbiguousSwap;
  if (mode == FrameMode::upright) {
    if (swap) {
      turns = {canonical_turn(1, 0), canonical_turn(1, 1), canonical_turn(1, 2), canonical_turn(1, 3)};
    } else if (frame.ambiguity & kAmbiguousSign0) {
      turns.push_back(canonical_turn(1, 2));
    }
  } else {
    const bool a0 = frame.ambiguity & kAmbiguousSign0, a1 = frame.ambiguity & kAmbiguousSign1;
    // Flipping x alone needs z flipped too (a half turn about y), y alone a half turn about x.
    if (a0) turns.push_back(canonical_turn(1, 2));
    if (a1) turns.push_back(canonical_turn(0, 2));
    if (a0 && a1) turns.push_back(canonical_turn(2, 2));
    if (swap) {
      const std::size_t n = turns.size();
      for (std::size_t i = 0; i < n; ++i) turns.push_back(turns[i] * canonical_turn(2, 1));
    }
  }
  std::vector<PatchFrame> out;
  out.reserve(turns.size());
  for (const glm::dmat3& t : turns) {
    PatchFrame f = frame;
    f.axes = frame.axes * t;
    out.push_back(f);
  }
  return out;
}

Descriptor moment_descriptor(std::span<const Vec3> points, const PatchFrame& frame) {
  std::array<double, kDescriptorSize> sum{};
  const glm::dmat3 rt = glm::transpose(frame.axes);
  const double inv = 1.0 / frame.scale;
  for (const Vec3& p : points) {
    const Vec3 q = (rt * (p - frame.centre)) * inv;
    double px[kMomentOrder + 1], py[kMomentOrder + 1], pz[kMomentOrder + 1];
    px[0] = py[0] = pz[0] = 1.0;
    for (int i = 1; i <= kMomentOrder; ++i) {
      px[i] = px[i - 1] * q.x;
      py[i] = py[i - 1] * q.y;
      pz[i] = pz[i - 1] * q.z;
    }
    std::size_t k = 0;
    for (int n = 0; n <= kMomentOrder; ++n)
      for (int a = n; a >= 0; --a)
        for (int b = n - a; b >= 0; --b) sum[k++] += px[a] * py[b] * pz[n - a - b];
  }
  Descriptor d{};
  const double w = points.empty() ? 0.0 : 1.0 / double(points.size());
  for (std::size_t i = 0; i < kDescriptorSize; ++i) d[i] = float(sum[i] * w);
  return d;
}

namespace {

struct MonomialTable {
  int index[kMomentOrder + 1][kMomentOrder + 1][kMomentOrder + 1]{};
  MonomialTable() {
    int k = 0;
    for (int n = 0; n <= kMomentOrder; ++n)
      for (int a = n; a >= 0; --a)
        for (int b = n - a; b >= 0; --b) index[a][b][n - a - b] = k++;
  }
};

const MonomialTable& monomials() {
  static const MonomialTable table;
  return table;
}

}  // namespace

Descriptor variant_moments(const Descriptor& m, const PatchFrame& base, const PatchFrame& variant) {
  // q' = T^T q with T = base.axes^T variant.axes; each q'_i = sign_i q_{perm_i}.
  const glm::dmat3 t = glm::transpose(base.axes) * variant.axes;
  int perm[3];
  double sign[3];
  for (int i = 0; i < 3; ++i) {  // row i of T^T is column i of T
    int best = 0;
    for (int j = 1; j < 3; ++j)
      if (std::abs(t[i][j]) > std::abs(t[i][best])) best = j;
    perm[i] = best;
    sign[i] = t[i][best] < 0 ? -1.0 : 1.0;
  }
  const MonomialTable& tab = monomials();
  Descriptor out{};
  for (int n = 0; n <= kMomentOrder; ++n)
    for (int a = n; a >= 0; --a)
      for (int b = n - a; b >= 0; --b) {
        const int e[3] = {a, b, n - a - b};
        int src[3] = {0, 0, 0};
        double s = 1.0;
        for (int i = 0; i < 3; ++i) {
          src[perm[i]] += e[i];
          if (e[i] & 1) s *= sign[i];
        }
        out[std::size_t(tab.index[a][b][n - a - b])] = float(s * double(m[std::size_t(tab.index[src[0]][src[1]][src[2]])]));
      }
  return out;
}

void apply_weighting(Descriptor& d, DescriptorWeighting weighting) {
  if (weighting == DescriptorWeighting::plain) return;
  std::size_t k = 0;
  double double_factorial = 1.0;  // (2n-1)!!
  for (int n = 0; n <= kMomentOrder; ++n) {
    if (n > 0) double_factorial *= double(2 * n - 1);
    const double terms = double((n + 1) * (n + 2) / 2);
    const float weight = float(1.0 / (std::sqrt(double_factorial) * std::sqrt(terms)));
    for (int i = 0; i < (n + 1) * (n + 2) / 2; ++i) d[k++] *= weight;
  }
}

Transform placement_from_frames(const PatchFrame& element, const PatchFrame& target) {
  const glm::dmat3 r = target.axes * glm::transpose(element.axes);
  const double s = target.scale / element.scale;
  Transform t;
  t.rotation = glm::normalize(glm::quat_cast(r));
  t.scale = Vec3(s);
  t.translation = target.centre - t.rotation * (element.centre * s);
  return t;
}

}  // namespace tools
