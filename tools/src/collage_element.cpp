// Pre-processing of one collage element, and its byte form.
#include <chrono>
#include <cstring>

#include "collage_internal.hpp"
#include "tools/surface_sampling.hpp"

namespace tools {

using namespace collage_detail;

namespace {

void check_options(const PreprocessOptions& o) {
  if (o.samples < 64 || o.samples > 2'000'000) throw CollageError("preprocess_element: samples must be in [64, 2e6]");
  if (o.patch_centres < 1 || o.patch_centres > o.samples)
    throw CollageError("preprocess_element: patch_centres must be in [1, samples]");
  if (o.score_samples < 16 || o.score_samples > 1'000'000)
    throw CollageError("preprocess_element: score_samples must be in [16, 1e6]");
  if (o.grid_resolution < 4 || o.grid_resolution > 256)
    throw CollageError("preprocess_element: grid_resolution must be in [4, 256]");
  if (o.min_patch_points < 4) throw CollageError("preprocess_element: min_patch_points must be at least 4");
  check_radii(o.patch_radii, "preprocess_element");
}

}  // namespace

CollageElement preprocess_element(const PolygonMesh& mesh, const PreprocessOptions& options, const CollageControl& control) {
  check_options(options);
  check_mesh(mesh, "preprocess_element");
  poll(control, "element", 0.0);
  CollageElement e;
  e.options = options;
  if (!(sample_surface(mesh, 0, 0).total_area > 0.0))
    throw CollageError("preprocess_element: the mesh has no surface (no face of positive area)");
  const SurfaceSampling s = sample_surface(mesh, options.samples, options.seed);
  e.area = s.total_area;
  std::vector<Vec3> points;
  points.reserve(s.samples.size());
  for (const auto& p : s.samples) points.push_back(p.position);
  e.box = oriented_bounding_box(mesh);
  e.diagonal = e.box.diagonal();
  e.bounds = mesh.bounding_box();
  if (!(e.diagonal > 0.0)) throw CollageError("preprocess_element: the mesh has no extent");
  e.patch_centres.assign(points.begin(), points.begin() + std::ptrdiff_t(options.patch_centres));
  // A second, independent stream for the score samples.
  const SurfaceSampling score = sample_surface(mesh, options.score_samples, options.seed ^ 0x9e3779b97f4a7c15ull);
  e.score_samples.reserve(score.samples.size());
  for (const auto& p : score.samples) e.score_samples.push_back(p.position);

  std::vector<double> radii;
  for (double r : options.patch_radii) radii.push_back(r * e.diagonal);
  e.patches = compute_patches(points, options.patch_centres, radii, options.min_patch_points, options.tolerances, control,
                              "element patches");

  // Local grid: distance to the surface (coverage) and the inside mask (overlap).
  // The margin holds the largest coverage distance a sensible placement asks
  // for (a coverage distance of 0.02 target diagonals on an element placed
  // at a tenth of the target's size is 0.2 element diagonals).
  e.grid = VoxelGrid::around(e.bounds, options.grid_resolution, 0.2 * e.diagonal);
  const std::vector<Vec3> lattice = lattice_points_on_surface(mesh, 0.5 * e.grid.cell);
  const std::vector<std::uint8_t> surface = mark_points(e.grid, lattice);
  const std::vector<float> d2 = squared_distance_transform(surface, e.grid.dims);
  e.distance.resize(d2.size());
  for (std::size_t i = 0; i < d2.size(); ++i) e.distance[i] = float(std::sqrt(double(d2[i])) * e.grid.cell);
  e.inside = inside_voxels(mesh, e.grid);
  for (std::size_t i = 0; i < e.inside.size(); ++i) {
    if (surface[i]) e.inside[i] = 1;  // a thin wall's own voxels are its volume
    e.inside_count += e.inside[i];
  }
  poll(control, "element", 1.0);
  return e;
}

// --- byte form -------------------------------------------------------------

namespace {

constexpr char kMagic[6] = {'A', 'C', 'C', 'O', 'L', 'E'};

class Writer {
 public:
  std::vector<std::uint8_t> bytes;
  template <class T>
  void raw(const T& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    const std::size_t at = bytes.size();
    bytes.resize(at + sizeof(T));
    std::memcpy(bytes.data() + at, &v, sizeof(T));
  }
  void vec3(const Vec3& v) { raw(v.x), raw(v.y), raw(v.z); }
  void u64(std::uint64_t v) { raw(v); }
  template <class T>
  void array(const std::vector<T>& v) {
    u64(v.size());
    if (!v.empty()) {
      const std::size_t at = bytes.size();
      bytes.resize(at + v.size() * sizeof(T));
      std::memcpy(bytes.data() + at, v.data(), v.size() * sizeof(T));
    }
  }
};

class Reader {
 public:
  explicit Reader(std::span<const std::uint8_t> b) : b_(b) {}
  template <class T>
  T raw() {
    if (b_.size() - pos_ < sizeof(T)) throw CollageError("decode_collage_element: truncated bytes");
    T v;
    std::memcpy(&v, b_.data() + pos_, sizeof(T));
    pos_ += sizeof(T);
    return v;
  }
  double finite() {
    const double v = raw<double>();
    if (!std::isfinite(v)) throw CollageError("decode_collage_element: a value is not finite");
    return v;
  }
  Vec3 vec3() {
    const double x = finite(), y = finite(), z = finite();
    return {x, y, z};
  }
  template <class T>
  std::vector<T> array(std::size_t max_count) {
    const auto n = raw<std::uint64_t>();
    if (n > max_count || n * sizeof(T) > b_.size() - pos_) throw CollageError("decode_collage_element: an array size is out of range or truncated");
    std::vector<T> v(n);
    if (n) std::memcpy(v.data(), b_.data() + pos_, n * sizeof(T));
    pos_ += n * sizeof(T);
    return v;
  }
  [[nodiscard]] bool done() const { return pos_ == b_.size(); }

 private:
  std::span<const std::uint8_t> b_;
  std::size_t pos_ = 0;
};

void write_frame(Writer& w, const PatchFrame& f) {
  w.vec3(f.centre);
  for (int c = 0; c < 3; ++c) w.vec3(f.axes[c]);
  w.raw(f.scale);
  w.raw(f.ambiguity);
}

PatchFrame read_frame(Reader& r) {
  PatchFrame f;
  f.centre = r.vec3();
  for (int c = 0; c < 3; ++c) f.axes[c] = r.vec3();
  f.scale = r.finite();
  if (!(f.scale > 0.0)) throw CollageError("decode_collage_element: a patch scale is not positive");
  f.ambiguity = r.raw<std::uint8_t>();
  return f;
}

void write_patches(Writer& w, const std::vector<PatchRecord>& patches) {
  w.u64(patches.size());
  for (const PatchRecord& p : patches) {
    write_frame(w, p.frame);
    w.raw(p.moments);
    w.raw(p.centre);
    w.raw(p.radius);
  }
}

std::vector<PatchRecord> read_patches(Reader& r, std::size_t centres, std::size_t radii) {
  const auto n = r.raw<std::uint64_t>();
  if (n > centres * radii) throw CollageError("decode_collage_element: more patches than centres x radii");
  std::vector<PatchRecord> out(n);
  for (PatchRecord& p : out) {
    p.frame = read_frame(r);
    p.moments = r.raw<Descriptor>();
    for (float v : p.moments)
      if (!std::isfinite(v)) throw CollageError("decode_collage_element: a moment is not finite");
    p.centre = r.raw<std::uint32_t>();
    p.radius = r.raw<std::uint8_t>();
    if (p.centre >= centres || p.radius >= radii) throw CollageError("decode_collage_element: a patch index is out of range");
  }
  return out;
}

}  // namespace

std::vector<std::uint8_t> encode_collage_element(const CollageElement& e) {
  Writer w;
  for (char c : kMagic) w.raw(c);
  w.raw(kCollageElementVersion);
  const PreprocessOptions& o = e.options;
  w.u64(o.samples), w.u64(o.patch_centres), w.u64(o.min_patch_points), w.u64(o.score_samples);
  w.raw(std::int32_t(o.grid_resolution));
  w.u64(o.seed);
  w.raw(o.tolerances.min_skewness), w.raw(o.tolerances.min_anisotropy);
  w.array(o.patch_radii);
  w.vec3(e.box.center);
  for (const Vec3& a : e.box.axes) w.vec3(a);
  w.vec3(e.box.half_extents);
  w.raw(e.diagonal);
  w.vec3(e.bounds.min), w.vec3(e.bounds.max);
  w.raw(e.area);
  w.array(e.patch_centres);
  w.array(e.score_samples);
  write_patches(w, e.patches.upright);
  write_patches(w, e.patches.free);
  w.vec3(e.grid.origin);
  w.raw(e.grid.cell);
  w.raw(e.grid.dims.x), w.raw(e.grid.dims.y), w.raw(e.grid.dims.z);
  w.array(e.distance);
  w.array(e.inside);
  w.raw(e.inside_count);
  return std::move(w.bytes);
}

CollageElement decode_collage_element(std::span<const std::uint8_t> bytes) {
  Reader r(bytes);
  for (char c : kMagic)
    if (r.raw<char>() != c) throw CollageError("decode_collage_element: not a collage element (bad magic)");
  const auto version = r.raw<std::uint16_t>();
  if (version != kCollageElementVersion)
    throw CollageError("decode_collage_element: version " + std::to_string(version) + ", this build reads " +
                       std::to_string(kCollageElementVersion) + " (pre-process again)");
  CollageElement e;
  PreprocessOptions& o = e.options;
  o.samples = r.raw<std::uint64_t>(), o.patch_centres = r.raw<std::uint64_t>();
  o.min_patch_points = r.raw<std::uint64_t>(), o.score_samples = r.raw<std::uint64_t>();
  o.grid_resolution = r.raw<std::int32_t>();
  o.seed = r.raw<std::uint64_t>();
  o.tolerances.min_skewness = r.finite(), o.tolerances.min_anisotropy = r.finite();
  o.patch_radii = r.array<double>(32);
  try {
    check_options(o);
  } catch (const CollageError& err) {
    throw CollageError(std::string("decode_collage_element: stored options out of range (") + err.what() + ")");
  }
  e.box.center = r.vec3();
  for (Vec3& a : e.box.axes) a = r.vec3();
  e.box.half_extents = r.vec3();
  e.diagonal = r.finite();
  e.bounds.min = r.vec3(), e.bounds.max = r.vec3();
  e.area = r.finite();
  if (!(e.diagonal > 0.0) || !(e.area > 0.0) || e.bounds.empty())
    throw CollageError("decode_collage_element: empty shape");
  e.patch_centres = r.array<Vec3>(o.patch_centres);
  e.score_samples = r.array<Vec3>(o.score_samples);
  if (e.patch_centres.size() != o.patch_centres || e.score_samples.size() != o.score_samples)
    throw CollageError("decode_collage_element: sample counts disagree with the options");
  for (const auto* v : {&e.patch_centres, &e.score_samples})
    for (const Vec3& p : *v)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        throw CollageError("decode_collage_element: a sample is not finite");
  e.patches.upright = read_patches(r, o.patch_centres, o.patch_radii.size());
  e.patches.free = read_patches(r, o.patch_centres, o.patch_radii.size());
  e.grid.origin = r.vec3();
  e.grid.cell = r.finite();
  e.grid.dims.x = r.raw<int>(), e.grid.dims.y = r.raw<int>(), e.grid.dims.z = r.raw<int>();
  for (int a = 0; a < 3; ++a)
    if (e.grid.dims[a] < 1 || e.grid.dims[a] > 4096) throw CollageError("decode_collage_element: grid size out of range");
  if (!(e.grid.cell > 0.0)) throw CollageError("decode_collage_element: grid cell not positive");
  e.distance = r.array<float>(e.grid.count());
  e.inside = r.array<std::uint8_t>(e.grid.count());
  if (e.distance.size() != e.grid.count() || e.inside.size() != e.grid.count())
    throw CollageError("decode_collage_element: grid arrays disagree with the grid size");
  e.inside_count = r.raw<std::uint32_t>();
  std::uint32_t count = 0;
  for (std::uint8_t v : e.inside) count += v ? 1 : 0;
  if (count != e.inside_count) throw CollageError("decode_collage_element: inside count disagrees with the mask");
  if (!r.done()) throw CollageError("decode_collage_element: trailing bytes");
  return e;
}

}  // namespace tools
