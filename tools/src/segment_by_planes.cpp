#include "tools/segment_by_planes.hpp"

#include <chrono>

namespace tools {

SegmentResult segment_by_planes(const PolygonMesh& mesh, std::span<const CutPlane> planes, const CutOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  SegmentResult result;
  result.pieces.push_back({mesh, std::vector<bool>(mesh.face_count(), false), {}});

  for (std::size_t k = 0; k < planes.size(); ++k) {
    CutReport summed;
    std::vector<SegmentPiece> next;
    for (SegmentPiece& piece : result.pieces) {
      CutOptions o = options;
      o.input_is_cap = &piece.is_cap;
      CutResult cut = cut_by_plane(piece.mesh, planes[k], o);
      summed += cut.report;
      const bool split = cut.front.face_count() > 0 && cut.back.face_count() > 0;
      if (!split) {
        next.push_back(std::move(piece));
        continue;
      }
      // Back first, then front: with upward normals, pieces come out bottom to top.
      SegmentPiece back{std::move(cut.back), std::move(cut.back_is_cap), piece.sides};
      back.sides.emplace_back(k, CutSide::back);
      SegmentPiece front{std::move(cut.front), std::move(cut.front_is_cap), std::move(piece.sides)};
      front.sides.emplace_back(k, CutSide::front);
      next.push_back(std::move(back));
      next.push_back(std::move(front));
    }
    result.pieces = std::move(next);
    result.report.cuts.push_back(std::move(summed));
  }
  std::erase_if(result.pieces, [](const SegmentPiece& p) { return p.mesh.face_count() == 0; });
  result.report.total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  return result;
}

}  // namespace tools
