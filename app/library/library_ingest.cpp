#include "library_ingest.hpp"

#include <chrono>
#include <cmath>
#include <map>
#include <numbers>

#include "component_source.hpp"
#include "cut_spec.hpp"
#include "imaging/image.hpp"
#include "texture_images.hpp"
#include "tools/component_label.hpp"
#include "tools/edge_topology.hpp"
#include "tools/mesh_measures.hpp"
#include "tools/normal_table.hpp"
#include "tools/planar_regions.hpp"
#include "tools/segment_by_planes.hpp"

namespace app {

namespace {

using Clock = std::chrono::steady_clock;
double ms_since(Clock::time_point t) { return std::chrono::duration<double, std::milli>(Clock::now() - t).count(); }

nlohmann::json vec(const tools::Vec3& v) { return {v.x, v.y, v.z}; }

}  // namespace

nlohmann::json component_metadata_json(const tools::PolygonMesh& mesh) {
  const tools::NormalTable table(mesh);
  const auto topo = tools::build_edge_topology(mesh);
  const auto regions = tools::find_planar_regions(mesh, topo);
  nlohmann::json normals = nlohmann::json::array();
  for (tools::NormalTable::Index e = 0; e < table.distinct_count(); ++e) {
    const auto faces = table.faces(e);
    normals.push_back({{"normal", vec(table.normal(e))}, {"faces", std::vector<tools::NormalTable::Index>(faces.begin(), faces.end())}});
  }
  nlohmann::json out_regions = nlohmann::json::array();
  for (const auto r : regions)
    out_regions.push_back({{"normal", vec(r.normal)}, {"centroid", vec(r.centroid)}, {"area", r.area},
                           {"faces", std::vector<tools::PlanarRegion::Index>(r.faces.begin(), r.faces.end())}});
  return {{"tolerance_degrees", table.tolerance() * 180.0 / std::numbers::pi},
          {"normals", normals},
          {"regions", out_regions}};
}

ModelFileForLibrary read_model_file_for_library(const std::filesystem::path& path) {
  ModelFileForLibrary out{import_model_file(path), {}};
  // Faces with three distinct corners on one line survive import: a model of
  // nothing else has no plane to cut or to snap to.
  if (!(tools::mesh_area(out.imported.mesh) > 0.0))
    throw std::runtime_error(path.string() + ": no face has any area (the corners of every face lie on one line or "
                                             "coincide), so there is nothing to cut, snap or show");
  for (const std::string& m : out.imported.report.missing_textures)
    out.notes.push_back("texture not kept (no such file), the parts keep their colour: " + m);
  for (const std::string& m : out.imported.report.refused_files)
    out.notes.push_back("not read, the parts keep their colour: " + m);
  return out;
}

std::vector<NewTexture> library_textures(const tools::ImportedModel& model) {
  std::vector<NewTexture> out;
  for (std::size_t n = 0; n < model.textures.size(); ++n) {
    const tools::EmbeddedTexture& t = model.textures[n];
    std::string name = t.name;
    if (name.empty()) {
      name = "embedded";
      name.append(std::to_string(n)).append(".").append(t.compressed() ? t.format_hint : "png");
    }
    out.push_back({name, t.compressed() ? t.bytes : imaging::encode_png(embedded_texture_image(t))});
  }
  return out;
}

const char* unit_basis_name(tools::UnitBasis basis) {
  switch (basis) {
    case tools::UnitBasis::given: return "given";
    case tools::UnitBasis::file: return "file";
    case tools::UnitBasis::assumed: return "assumed";
    case tools::UnitBasis::from_size: return "size";
  }
  return "given";
}

NewSourceModel ingest(const IngestInput& given, const ThumbnailRenderer& thumbnails, IngestReport* report) {
  IngestReport r;
  auto t = Clock::now();
  // Scaled before cutting rather than after: every stored coordinate (pieces,
  // the whole model, placement, regions) is then in metres alike, and the
  // cut's tolerances are relative to the model's size anyway.
  const double s = given.units.metres_per_unit;
  if (!(std::isfinite(s) && s > 0.0))
    throw std::invalid_argument("ingest: metres per unit must be positive and finite (got " + std::to_string(s) + ")");
  IngestInput scaled;
  const IngestInput& input = s == 1.0 ? given : scaled;
  if (s != 1.0) {
    scaled = given;
    for (tools::Vec3& p : scaled.mesh.positions()) p *= s;
    for (tools::CutPlane& c : scaled.cuts) {
      c.point *= s;
      if (c.rectangle) {
        c.rectangle->half_width *= s;
        c.rectangle->half_height *= s;
      }
    }
  }
  const tools::SegmentResult segments = tools::segment_by_planes(input.mesh, input.cuts);
  r.segment_ms = ms_since(t);
  r.pieces = segments.pieces.size();
  for (const auto& c : segments.report.cuts) {
    r.loops_cut += c.loops_cut;
    r.loops_skipped += c.loops_skipped;
    r.open_chains += c.open_chains.size();
  }

  NewSourceModel model;
  model.name = input.name;
  model.source = input.source;
  model.attribution = input.attribution;
  model.mesh = input.mesh;
  const tools::Vec3 centre = input.mesh.bounding_box().center();
  // Labels first, so names can number only the labels that repeat.
  std::vector<std::string> labels;
  std::map<std::string, int> label_count;
  // A piece of no area (faces in a cut plane, a sliver of degenerate faces)
  // would be a component with nothing to snap to: left out, and counted.
  std::vector<const tools::SegmentPiece*> pieces;
  for (const tools::SegmentPiece& piece : segments.pieces) {
    if (tools::mesh_area(piece.mesh) > 0.0)
      pieces.push_back(&piece);
    else
      ++r.pieces_without_area;
  }
  for (const tools::SegmentPiece* piece_ptr : pieces) {
    const tools::SegmentPiece& piece = *piece_ptr;
    std::vector<tools::LabelCut> label_cuts;
    for (const auto& [cut, side] : piece.sides)
      label_cuts.push_back({input.cuts[cut].point, input.cuts[cut].normal, side == tools::CutSide::front});
    labels.emplace_back(tools::to_string(tools::suggest_component_label(label_cuts, centre)));
    ++label_count[labels.back()];
  }
  std::map<std::string, int> label_seen;
  std::size_t index = 0;
  for (const tools::SegmentPiece* piece_ptr : pieces) {
    const tools::SegmentPiece& piece = *piece_ptr;
    const std::string& label = labels[index++];
    nlohmann::json made_by = nlohmann::json::array();
    for (const auto& [cut, side] : piece.sides) {
      nlohmann::json j = cut_to_json(input.cuts[cut]);
      j["side"] = side == tools::CutSide::front ? "front" : "back";
      made_by.push_back(j);
    }
    NewComponent c;
    c.name = input.name;
    c.name.append(" ").append(label);
    if (label_count[label] > 1) c.name.append(" ").append(std::to_string(++label_seen[label]));
    c.label = label;
    c.suggested_label = label;
    const auto box = piece.mesh.bounding_box();
    std::vector<std::size_t> cap_faces;
    for (std::size_t f = 0; f < piece.is_cap.size(); ++f)
      if (piece.is_cap[f]) cap_faces.push_back(f);
    c.placement = {{"cuts", made_by},
                   {"bbox", {{"min", vec(box.min)}, {"max", vec(box.max)}}},
                   {"source_bbox", {{"min", vec(input.mesh.bounding_box().min)}, {"max", vec(input.mesh.bounding_box().max)}}},
                   {"cap_faces", cap_faces},
                   {"units", {{"metres_per_unit", s}, {"basis", unit_basis_name(given.units.basis)}}}};
    t = Clock::now();
    if (input.with_metadata) c.metadata = component_metadata_json(piece.mesh);
    r.metadata_ms += ms_since(t);
    c.mesh = piece.mesh;
    if (thumbnails) {
      t = Clock::now();
      c.thumbnail_png = thumbnails(c.mesh);
      r.thumbnail_ms += ms_since(t);
    }
    model.components.push_back(std::move(c));
  }
  if (model.components.empty())
    throw std::runtime_error(input.name + ": the cuts left no piece with any area, so there is no component to add");
  if (report) *report = r;
  return model;
}

}  // namespace app

#include <system_error>
#include <unistd.h>

#include "content/builtin_buildings.hpp"

namespace app {

std::vector<tools::CutPlane> builtin_cut_planes(const std::string& building_name) {
  const content::BuiltinBuilding* b = content::find_builtin_building(building_name);
  if (!b) throw std::invalid_argument("no built-in building named '" + building_name + "'");
  std::vector<tools::CutPlane> planes;
  for (const content::BuiltinCut& c : b->cuts) {
    tools::CutPlane p;
    p.point = c.point;
    p.normal = c.normal;
    if (c.up && c.half_extents) p.rectangle = tools::CutRectangle{*c.up, c.half_extents->x, c.half_extents->y};
    planes.push_back(p);
  }
  return planes;
}

std::size_t build_builtin_library(const std::filesystem::path& path, const ThumbnailRenderer& thumbnails) {
  // Build beside the target and rename, so an interrupted build never leaves
  // a half-filled library where the app will look for one.
  const auto tmp = path.parent_path() / (path.filename().string() + ".building" + std::to_string(::getpid()));
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  std::size_t components = 0;
  {
    ComponentLibrary library(tmp);
    for (const content::BuiltinBuilding& b : content::builtin_buildings()) {
      IngestInput input{b.title, "builtin:" + b.name, "archcollage built-in content (generated)", b.generate(),
                        builtin_cut_planes(b.name)};
      const NewSourceModel model = ingest(input, thumbnails);
      components += model.components.size();
      library.add(model);
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw std::runtime_error(path.string() + ": cannot write the built-in library: " + ec.message());
  return components;
}

}  // namespace app
