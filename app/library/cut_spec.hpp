// Cut planes as users write them: on the command line
// ("px,py,pz,nx,ny,nz" or, bounded, "px,py,pz,nx,ny,nz,hw,hh,ux,uy,uz")
// or in a JSON file ({"cuts": [{"point": [..], "normal": [..],
// "extent": [hw, hh], "up": [..]}, ...]}, extent and up optional).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/cut_by_plane.hpp"

namespace app {

/// \throw UsageError naming the option and what is wrong.
[[nodiscard]] tools::CutPlane parse_cut_argument(const std::string& option, const std::string& text);

/// A plane from --plane px,py,pz,nx,ny,nz with optional --extent hw,hh and --up ux,uy,uz.
[[nodiscard]] tools::CutPlane make_cut_plane(const std::vector<double>& plane, const std::vector<double>* extent,
                                             const std::vector<double>* up);

/// \throw UsageError (prefixed by `where`) on a zero normal, non-positive extents or up parallel to the normal.
void check_cut_plane(const tools::CutPlane& plane, const std::string& where);

/// \throw std::runtime_error naming the file and the entry that is wrong.
[[nodiscard]] std::vector<tools::CutPlane> read_cut_file(const std::filesystem::path& path);
[[nodiscard]] std::vector<tools::CutPlane> cuts_from_json(const nlohmann::json& j, const std::string& where);
[[nodiscard]] nlohmann::json cut_to_json(const tools::CutPlane& plane);

}  // namespace app
