#include "massing.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace app {

tools::PolygonMesh massing_mesh(const std::vector<MassingBox>& boxes) {
  if (boxes.empty()) throw std::invalid_argument("a massing needs at least one box");
  tools::PolygonMesh mesh;
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const MassingBox& b = boxes[k];
    for (double v : {b.width, b.depth, b.height})
      if (!(v > 0.0) || !std::isfinite(v))
        throw std::invalid_argument("massing box " + std::to_string(k + 1) + ": sizes must be positive numbers of metres");
    for (double v : {b.x, b.z, b.base})
      if (!std::isfinite(v)) throw std::invalid_argument("massing box " + std::to_string(k + 1) + ": position is not a number");
    const double x0 = b.x, x1 = b.x + b.width, y0 = b.base, y1 = b.base + b.height, z0 = b.z, z1 = b.z + b.depth;
    tools::PolygonMesh::Index v[8];
    for (int i = 0; i < 8; ++i) v[i] = mesh.add_vertex({i & 1 ? x1 : x0, i & 2 ? y1 : y0, i & 4 ? z1 : z0});
    // Counter-clockwise seen from outside.
    mesh.add_face({v[0], v[4], v[6], v[2]});  // -x
    mesh.add_face({v[1], v[3], v[7], v[5]});  // +x
    mesh.add_face({v[0], v[1], v[5], v[4]});  // -y
    mesh.add_face({v[2], v[6], v[7], v[3]});  // +y
    mesh.add_face({v[0], v[2], v[3], v[1]});  // -z
    mesh.add_face({v[4], v[5], v[7], v[6]});  // +z
  }
  return mesh;
}

std::vector<MassingBox> parse_massing(const std::string& text) {
  std::vector<MassingBox> out;
  std::stringstream all(text);
  std::string item;
  while (std::getline(all, item, ';')) {
    if (item.find_first_not_of(" \t\n") == std::string::npos) continue;
    const std::string where = "massing box " + std::to_string(out.size() + 1) + " ('" + item + "')";
    std::string sizes = item, position;
    if (const auto at = item.find("at"); at != std::string::npos) {
      sizes = item.substr(0, at);
      position = item.substr(at + 2);
    }
    for (char& c : sizes)
      if (c == 'x' || c == 'X' || c == '*') c = ' ';
    for (char& c : position)
      if (c == ',') c = ' ';
    MassingBox b;
    std::istringstream s(sizes), p(position);
    if (!(s >> b.width >> b.depth >> b.height)) throw std::invalid_argument(where + ": expected W x D x H in metres");
    std::string rest;
    if (s >> rest) throw std::invalid_argument(where + ": more than three sizes");
    if (!position.empty()) {
      if (!(p >> b.x >> b.z)) throw std::invalid_argument(where + ": expected 'at X,Z' (metres)");
      if (!(p >> b.base)) b.base = 0.0;
    }
    out.push_back(b);
  }
  (void)massing_mesh(out);  // the same checks as the mesh makes
  return out;
}

}  // namespace app
