#include "cut_spec.hpp"

#include <cmath>

#include <glm/geometric.hpp>

#include "cli_args.hpp"
#include "tools/atomic_file.hpp"
#include "tools/cut_plane.hpp"

namespace app {

void check_cut_plane(const tools::CutPlane& p, const std::string& where) {
  if (glm::length(p.normal) == 0.0) throw UsageError(where + ": the plane normal is zero");
  if (p.rectangle) {
    const auto& r = *p.rectangle;
    if (!(r.half_width > 0.0) || !(r.half_height > 0.0))
      throw UsageError(where + ": the extent (half width, half height) must be positive");
    const double c = glm::length(glm::cross(glm::normalize(r.up), glm::normalize(p.normal)));
    if (!(c > 1e-6)) throw UsageError(where + ": the up direction must not be parallel to the normal");
  }
}

tools::CutPlane make_cut_plane(const std::vector<double>& plane, const std::vector<double>* extent,
                               const std::vector<double>* up) {
  tools::CutPlane p;
  p.point = {plane[0], plane[1], plane[2]};
  p.normal = {plane[3], plane[4], plane[5]};
  if (extent) {
    tools::CutRectangle r;
    r.half_width = (*extent)[0];
    r.half_height = (*extent)[1];
    r.up = up ? tools::Vec3((*up)[0], (*up)[1], (*up)[2]) : tools::default_plane_up(p.normal);
    p.rectangle = r;
  }
  return p;
}

tools::CutPlane parse_cut_argument(const std::string& option, const std::string& text) {
  std::size_t commas = 0;
  for (char c : text) commas += c == ',';
  std::vector<double> v;
  if (commas == 5) {
    v = parse_numbers("--" + option, text, 6);
    const auto p = make_cut_plane(v, nullptr, nullptr);
    check_cut_plane(p, "--" + option);
    return p;
  }
  if (commas == 10) {
    v = parse_numbers("--" + option, text, 11);
    const std::vector<double> plane(v.begin(), v.begin() + 6), extent(v.begin() + 6, v.begin() + 8),
        up(v.begin() + 8, v.end());
    const auto p = make_cut_plane(plane, &extent, &up);
    check_cut_plane(p, "--" + option);
    return p;
  }
  throw UsageError("--" + option + ": expected px,py,pz,nx,ny,nz (6 numbers) or px,py,pz,nx,ny,nz,hw,hh,ux,uy,uz " +
                   "(11 numbers, a bounded plane), got '" + text + "'");
}

std::vector<tools::CutPlane> cuts_from_json(const nlohmann::json& j, const std::string& where) {
  if (!j.is_object() || !j.contains("cuts") || !j["cuts"].is_array())
    throw std::runtime_error(where + ": expected {\"cuts\": [ ... ]}");
  std::vector<tools::CutPlane> out;
  std::size_t index = 0;
  for (const auto& c : j["cuts"]) {
    const std::string at = where + ": cut " + std::to_string(index++);
    auto numbers = [&](const char* key, std::size_t n) {
      if (!c.contains(key) || !c[key].is_array() || c[key].size() != n)
        throw std::runtime_error(at + ": \"" + key + "\" must be an array of " + std::to_string(n) + " numbers");
      std::vector<double> v;
      for (const auto& x : c[key]) {
        if (!x.is_number() || !std::isfinite(x.get<double>()))
          throw std::runtime_error(at + ": \"" + key + "\" must hold finite numbers");
        v.push_back(x.get<double>());
      }
      return v;
    };
    std::vector<double> plane = numbers("point", 3);
    const auto n = numbers("normal", 3);
    plane.insert(plane.end(), n.begin(), n.end());
    std::vector<double> extent, up;
    if (c.contains("extent")) extent = numbers("extent", 2);
    if (c.contains("up")) up = numbers("up", 3);
    const auto p = make_cut_plane(plane, extent.empty() ? nullptr : &extent, up.empty() ? nullptr : &up);
    try {
      check_cut_plane(p, at);
    } catch (const UsageError& e) {
      throw std::runtime_error(e.what());
    }
    out.push_back(p);
  }
  return out;
}

std::vector<tools::CutPlane> read_cut_file(const std::filesystem::path& path) {
  const auto j = nlohmann::json::parse(tools::read_file(path), nullptr, false);
  if (j.is_discarded()) throw std::runtime_error(path.string() + ": not valid JSON");
  return cuts_from_json(j, path.string());
}

nlohmann::json cut_to_json(const tools::CutPlane& p) {
  nlohmann::json j = {{"point", {p.point.x, p.point.y, p.point.z}}, {"normal", {p.normal.x, p.normal.y, p.normal.z}}};
  if (p.rectangle) {
    j["extent"] = {p.rectangle->half_width, p.rectangle->half_height};
    j["up"] = {p.rectangle->up.x, p.rectangle->up.y, p.rectangle->up.z};
  }
  return j;
}

}  // namespace app
