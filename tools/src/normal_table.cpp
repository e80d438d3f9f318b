#include "tools/normal_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <stdexcept>
#include <string>

#include <glm/geometric.hpp>

namespace tools {

namespace {

// Cell coordinates take kAxisBits each; a brick key the top kAxisBits - 2
// of each, 24 bits, so the all-ones key never names a brick.
constexpr std::uint32_t kEmptyKey = ~std::uint32_t(0);
constexpr int kAxisBits = 10;
constexpr std::int64_t kAxisOffset = std::int64_t(1) << (kAxisBits - 1);
constexpr std::uint32_t kCellsPerBrick = 64;

// splitmix64 finaliser: cell keys of neighbouring directions differ in few
// bits, and the table size is a power of two, so the low bits must be mixed.
// (Also hashes the bits of recently seen normals.)
std::uint64_t mix(std::uint64_t k) {
  k ^= k >> 30;
  k *= 0xbf58476d1ce4e5b9ULL;
  k ^= k >> 27;
  k *= 0x94d049bb133111ebULL;
  k ^= k >> 31;
  return k;
}

struct RecentNormal {
  Vec3 normal;
  PolygonMesh::Index entry;
};
constexpr std::size_t kRecentSlots = 256;

std::size_t recent_slot(const Vec3& n) {
  std::uint64_t bits[3];
  std::memcpy(bits, &n.x, sizeof(double));
  std::memcpy(bits + 1, &n.y, sizeof(double));
  std::memcpy(bits + 2, &n.z, sizeof(double));
  return mix(bits[0] ^ (bits[1] * 0x9e3779b97f4a7c15ULL) ^ (bits[2] * 0xc2b2ae3d27d4eb4fULL)) % kRecentSlots;
}

}  // namespace

bool is_unit_normal(const Vec3& n) {
  const double len2 = glm::dot(n, n);
  return std::isfinite(len2) && std::abs(len2 - 1.0) < 1e-6;
}

Vec3 metadata_face_normal(const PolygonMesh& mesh, PolygonMesh::Index face) {
  const Vec3& stored = mesh.face_normal(face);
  if (is_unit_normal(stored)) return stored;
  const Vec3 n = newell_vector(mesh, face);
  const double len = glm::length(n);
  return len > 0.0 && std::isfinite(len) ? n / len : Vec3(0.0);
}

NormalTable::NormalTable(const PolygonMesh& mesh, double tolerance_radians) : tolerance_(tolerance_radians) {
  if (!(tolerance_radians > 0.0) || !(tolerance_radians <= 3.14159265358979323846 / 4.0))
    throw std::invalid_argument("normal tolerance must be in (0, pi/4] radians, got " +
                                std::to_string(tolerance_radians));
  cos_tolerance_ = std::cos(tolerance_radians);
  // Unit vectors within the tolerance are at most `chord` apart. An entry is
  // listed in every cell its ball of radius chord reaches; with cells six
  // chords wide that is 1 to 8 cells (2.4 on average), paid once per entry,
  // while each of the far more numerous queries reads one cell (the width
  // was measured against four and eight chords: docs/performance.md). The
  // slack covers rounding. The floor on the cell size
  // keeps cell coordinates within kAxisBits (entries reach to 1 + chord < 1.77
  // from the origin); below it, for tolerances under 0.04 degrees, cells are
  // wider than needed, which lengthens the lists but loses nothing.
  chord_ = 2.0 * std::sin(0.5 * tolerance_radians) * (1.0 + 1e-6) + 1e-12;
  cell_size_ = std::max(6.0 * chord_, 2.0 / double(kAxisOffset - 12));
  // Cells by multiplication (division is several times slower); x -> floor(x * c)
  // is monotone, so an entry's ball and a query inside it still meet in a cell.
  inverse_cell_size_ = 1.0 / cell_size_;

  const std::size_t faces = mesh.face_count();
  const auto& normals = mesh.face_normals();
  face_normal_.resize(faces);
  entry_of_face_.assign(faces, kNone);
  face_start_.resize(faces + 1);
  face_vertices_ = mesh.corner_vertices();
  for (Index f = 0; f < faces; ++f) face_start_[f] = static_cast<Index>(mesh.first_corner(f));
  face_start_[faces] = static_cast<Index>(mesh.corner_count());
  brick_slots_.assign(16, BrickSlot{kEmptyKey, kNone});
  std::vector<RecentNormal> recent_normals(kRecentSlots, RecentNormal{Vec3(0.0), kNone});
  std::vector<Index> faces_per_entry;
  // The entry count is only known at the end. Reserving for nearly the worst
  // case (every face its own normal, in 2.4 cells on average) costs address
  // space, while growing would copy these arrays repeatedly onto freshly
  // faulted pages, and shrinking them afterwards would copy them once more:
  // the table keeps the spare capacity, pages never touched that hold no memory.
  entry_normal_.reserve(faces);
  faces_per_entry.reserve(faces);
  grid_nodes_.reserve(4 * faces);
  // Bricks: at most 8 per entry, and about 4 per brick-sized patch of the
  // sphere (a surface meets a few cubes per cube-face of its area).
  const double brick = 4.0 * cell_size_, reach = 1.0 + chord_ + brick;
  const auto shell_bricks = std::size_t(4.0 * 4.0 * std::numbers::pi * reach * reach / (brick * brick)) + 64;
  cell_first_node_.reserve(std::min(8 * faces, shell_bricks) * kCellsPerBrick);

  for (Index f = 0; f < faces; ++f) {
    const Vec3 n = is_unit_normal(normals[f]) ? normals[f] : metadata_face_normal(mesh, f);
    face_normal_[f] = n;
    if (n == Vec3(0.0)) {
      ++degenerate_faces_;
      continue;
    }
    // Faces of one flat part usually carry bit-identical normals; remembering
    // recent answers skips the grid for them. Exact, not a heuristic: entries
    // are only ever appended, so the lowest matching entry for a direction
    // never changes once found (and a new entry is the match for its own normal).
    RecentNormal& recent = recent_normals[recent_slot(n)];
    Index e = recent.entry;
    if (recent.normal != n) {
      const Vec3 g = glm::floor(n * inverse_cell_size_);
      const CellRef c = cell_of(g.x, g.y, g.z);
      if (c.brick_key != last_brick_key_) {
        last_brick_key_ = c.brick_key;
        last_brick_ = find_brick(c.brick_key);
      }
      e = last_brick_ == kNone ? kNone : lowest_match(cell_first_node_[last_brick_ * kCellsPerBrick + c.cell], n);
    }
    if (e == kNone) {
      e = static_cast<Index>(entry_normal_.size());
      entry_normal_.push_back(n);
      faces_per_entry.push_back(0);
      insert_into_grid(e);
    }
    recent = RecentNormal{n, e};
    ++faces_per_entry[e];
    entry_of_face_[f] = e;
  }

  // Faces per entry as compressed rows: one allocation however many normals.
  entry_face_start_.assign(entry_normal_.size() + 1, 0);
  for (std::size_t e = 0; e < entry_normal_.size(); ++e)
    entry_face_start_[e + 1] = entry_face_start_[e] + faces_per_entry[e];
  entry_faces_.resize(entry_face_start_.back());
  for (Index f = 0; f < faces; ++f)
    if (entry_of_face_[f] != kNone) entry_faces_[entry_face_start_[entry_of_face_[f]]++] = f;
  // The fill advanced each start to the next entry's; shift back.
  for (std::size_t e = entry_normal_.size(); e > 0; --e) entry_face_start_[e] = entry_face_start_[e - 1];
  entry_face_start_[0] = 0;
}

NormalTable::CellRef NormalTable::cell_of(double x, double y, double z) const {
  const auto ux = std::uint32_t(std::int64_t(x) + kAxisOffset), uy = std::uint32_t(std::int64_t(y) + kAxisOffset),
             uz = std::uint32_t(std::int64_t(z) + kAxisOffset);
  const int brick_bits = kAxisBits - 2;
  return CellRef{(ux >> 2) | ((uy >> 2) << brick_bits) | ((uz >> 2) << (2 * brick_bits)),
                 (ux & 3) | ((uy & 3) << 2) | ((uz & 3) << 4)};
}

NormalTable::Index NormalTable::find_brick(std::uint32_t key) const {
  const std::size_t mask = brick_slots_.size() - 1;
  for (std::size_t i = mix(key) & mask;; i = (i + 1) & mask) {
    if (brick_slots_[i].key == key) return brick_slots_[i].brick;
    if (brick_slots_[i].key == kEmptyKey) return kNone;
  }
}

NormalTable::Index NormalTable::find_or_add_brick(std::uint32_t key) {
  if (key == last_brick_key_ && last_brick_ != kNone) return last_brick_;
  const Index bricks = static_cast<Index>(cell_first_node_.size() / kCellsPerBrick);
  if (2 * (bricks + 1) > brick_slots_.size()) {
    std::vector<BrickSlot> old = std::move(brick_slots_);
    brick_slots_.assign(old.size() * 2, BrickSlot{kEmptyKey, kNone});
    const std::size_t mask = brick_slots_.size() - 1;
    for (const BrickSlot& b : old) {
      if (b.key == kEmptyKey) continue;
      std::size_t i = mix(b.key) & mask;
      while (brick_slots_[i].key != kEmptyKey) i = (i + 1) & mask;
      brick_slots_[i] = b;
    }
  }
  const std::size_t mask = brick_slots_.size() - 1;
  std::size_t i = mix(key) & mask;
  while (brick_slots_[i].key != kEmptyKey && brick_slots_[i].key != key) i = (i + 1) & mask;
  if (brick_slots_[i].key == kEmptyKey) {
    brick_slots_[i] = BrickSlot{key, bricks};
    cell_first_node_.resize(cell_first_node_.size() + kCellsPerBrick, kNone);
  }
  last_brick_key_ = key;
  last_brick_ = brick_slots_[i].brick;
  return last_brick_;
}

void NormalTable::insert_into_grid(Index entry) {
  const Vec3& n = entry_normal_[entry];
  const Vec3 lo = glm::floor((n - chord_) * inverse_cell_size_), hi = glm::floor((n + chord_) * inverse_cell_size_);
  for (double x = lo.x; x <= hi.x; ++x)
    for (double y = lo.y; y <= hi.y; ++y)
      for (double z = lo.z; z <= hi.z; ++z) {
        const CellRef c = cell_of(x, y, z);
        Index& first = cell_first_node_[find_or_add_brick(c.brick_key) * kCellsPerBrick + c.cell];
        grid_nodes_.push_back(GridNode{entry, first});
        first = static_cast<Index>(grid_nodes_.size() - 1);
      }
}

NormalTable::Index NormalTable::lowest_match(Index first_node, const Vec3& n) const {
  // The list runs from the newest entry down; the answer is the lowest match.
  Index best = kNone;
  for (Index i = first_node; i != kNone; i = grid_nodes_[i].next)
    if (glm::dot(entry_normal_[grid_nodes_[i].entry], n) >= cos_tolerance_) best = grid_nodes_[i].entry;
  return best;
}

NormalTable::Index NormalTable::find_unit(const Vec3& n) const {
  const Vec3 g = glm::floor(n * inverse_cell_size_);
  const CellRef c = cell_of(g.x, g.y, g.z);
  const Index brick = find_brick(c.brick_key);
  return brick == kNone ? kNone : lowest_match(cell_first_node_[brick * kCellsPerBrick + c.cell], n);
}

NormalTable::Index NormalTable::find(const Vec3& n) const {
  const double len = glm::length(n);
  if (!(len > 0.0) || !std::isfinite(len)) return kNone;
  return find_unit(n / len);
}

std::vector<NormalTable::Entry> NormalTable::entries() const {
  std::vector<Entry> out;
  out.reserve(distinct_count());
  for (Index e = 0; e < distinct_count(); ++e) {
    const auto f = faces(e);
    out.push_back(Entry{entry_normal_[e], std::vector<Index>(f.begin(), f.end())});
  }
  return out;
}

std::vector<std::vector<NormalTable::Index>> NormalTable::vertex_indices(Index e) const {
  std::vector<std::vector<Index>> rows;
  rows.reserve(faces(e).size());
  for (Index f : faces(e)) {
    const auto verts = face_vertices(f);
    rows.emplace_back(verts.begin(), verts.end());
  }
  return rows;
}

std::vector<NormalTable::Index> NormalTable::distinct_vertices(Index e) const {
  std::vector<Index> out;
  for (Index f : faces(e)) {
    const auto verts = face_vertices(f);
    out.insert(out.end(), verts.begin(), verts.end());
  }
  std::sort(out.begin(), out.end());
  out.erase(std::unique(out.begin(), out.end()), out.end());
  return out;
}

}  // namespace tools
