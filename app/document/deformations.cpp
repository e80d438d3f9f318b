#include "deformations.hpp"

#include <atomic>
#include <cmath>
#include <limits>
#include <string>


namespace app {

namespace {

std::uint64_t next_version() {
  static std::atomic<std::uint64_t> last{0};
  return ++last;
}

const nlohmann::json& at(const nlohmann::json& j, const char* key) {
  if (!j.contains(key)) throw DeformationFormatError(std::string("\"") + key + "\" is missing");
  return j.at(key);
}

[[noreturn]] void wrong(const char* key, const std::string& what) {
  throw DeformationFormatError(std::string("\"") + key + "\" " + what);
}

tools::PolygonMesh::Index index(const nlohmann::json& v, const char* key) {
  if (!v.is_number_integer() || (v.is_number_integer() && !v.is_number_unsigned() && v.get<std::int64_t>() < 0) ||
      v.get<std::uint64_t>() >= tools::BezierDeformation::kNone)
    wrong(key, "must be made of face or vertex indices (integers from 0), not " + v.dump());
  return static_cast<tools::PolygonMesh::Index>(v.get<std::uint64_t>());
}

std::vector<tools::PolygonMesh::Index> indices(const nlohmann::json& j, const char* key) {
  const nlohmann::json& list = at(j, key);
  if (!list.is_array()) wrong(key, "must be a list of indices");
  std::vector<tools::PolygonMesh::Index> out;
  for (const nlohmann::json& v : list) out.push_back(index(v, key));
  return out;
}

double finite(const nlohmann::json& v, const char* key) {
  if (!v.is_number() || !std::isfinite(v.get<double>())) wrong(key, "must hold finite numbers, not " + v.dump());
  return v.get<double>();
}

int resolution(const nlohmann::json& v) {
  if (!v.is_number_integer() || v.get<std::int64_t>() < 1 || v.get<std::int64_t>() > tools::kMaxBezierResolution)
    wrong("resolution", "must be two integers from 1 to " + std::to_string(tools::kMaxBezierResolution) + ", not " +
                            v.dump());
  return int(v.get<std::int64_t>());
}

}  // namespace

Deformations::Deformations(std::vector<tools::BezierDeformation> list) {
  if (list.empty()) return;
  list_ = std::make_shared<const std::vector<tools::BezierDeformation>>(std::move(list));
  version_ = next_version();
}

const std::vector<tools::BezierDeformation>& Deformations::list() const {
  static const std::vector<tools::BezierDeformation> none;
  return list_ ? *list_ : none;
}

Deformations Deformations::with(std::size_t k, const tools::BezierDeformation& d) const {
  std::vector<tools::BezierDeformation> out = list();
  if (k < out.size()) out[k] = d;
  else out.push_back(d);
  return Deformations(std::move(out));
}

bool Deformations::operator==(const Deformations& other) const {
  if (version_ == other.version_) return true;
  if (size() != other.size()) return false;
  for (std::size_t k = 0; k < size(); ++k)
    if (!same_deformation((*this)[k], other[k])) return false;
  return true;
}

bool same_deformation(const tools::BezierDeformation& a, const tools::BezierDeformation& b) {
  return a.seed_face == b.seed_face && a.region_faces == b.region_faces && a.corners == b.corners &&
         a.offsets == b.offsets && a.resolution_u == b.resolution_u && a.resolution_v == b.resolution_v;
}

nlohmann::json deformation_to_json(const tools::BezierDeformation& d) {
  nlohmann::json offsets = nlohmann::json::array();
  for (int i = 0; i < 4; ++i)
    for (int j = 0; j < 4; ++j) offsets.push_back({d.offsets[i][j].x, d.offsets[i][j].y, d.offsets[i][j].z});
  return {{"type", "bezier"},
          {"seed_face", d.seed_face},
          {"region_faces", d.region_faces},
          {"corners", d.corners},
          {"offsets", offsets},
          {"resolution", {d.resolution_u, d.resolution_v}}};
}

tools::BezierDeformation deformation_from_json(const nlohmann::json& j) {
  if (!j.is_object()) throw DeformationFormatError(std::string("is not an object {\"type\": \"bezier\", ...} but ") + j.type_name());
  const nlohmann::json& type = at(j, "type");
  if (!type.is_string() || type.get<std::string>() != "bezier")
    wrong("type", "is " + type.dump() + ", which this build does not know (it knows \"bezier\")");
  tools::BezierDeformation d;
  d.seed_face = index(at(j, "seed_face"), "seed_face");
  d.region_faces = indices(j, "region_faces");
  const auto corners = indices(j, "corners");
  if (corners.size() != 4) wrong("corners", "must hold 4 vertex indices, not " + std::to_string(corners.size()));
  std::copy(corners.begin(), corners.end(), d.corners.begin());
  const nlohmann::json& offsets = at(j, "offsets");
  if (!offsets.is_array() || offsets.size() != 16) wrong("offsets", "must hold the 16 control-point offsets [x, y, z]");
  for (int k = 0; k < 16; ++k) {
    const nlohmann::json& o = offsets[std::size_t(k)];
    if (!o.is_array() || o.size() != 3) wrong("offsets", "must hold [x, y, z] triples, not " + o.dump());
    d.offsets[k / 4][k % 4] = {finite(o[0], "offsets"), finite(o[1], "offsets"), finite(o[2], "offsets")};
  }
  const nlohmann::json& res = at(j, "resolution");
  if (!res.is_array() || res.size() != 2) wrong("resolution", "must be two integers [N, M]");
  d.resolution_u = resolution(res[0]);
  d.resolution_v = resolution(res[1]);
  return d;
}

Deformations deformations_from_json(const nlohmann::json& list) {
  if (!list.is_array()) throw DeformationFormatError("\"deformations\" must be a list");
  std::vector<tools::BezierDeformation> out;
  for (std::size_t k = 0; k < list.size(); ++k) {
    try {
      out.push_back(deformation_from_json(list[k]));
    } catch (const DeformationFormatError& e) {
      throw DeformationFormatError("deformation " + std::to_string(k + 1) + ": " + e.what());
    }
  }
  return Deformations(std::move(out));
}

nlohmann::json deformations_to_json(const Deformations& list) {
  nlohmann::json out = nlohmann::json::array();
  for (const tools::BezierDeformation& d : list) out.push_back(deformation_to_json(d));
  return out;
}

}  // namespace app
