#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "tools/mesh_blob.hpp"

using tools::PolygonMesh;
using tools::Vec3;

namespace {

PolygonMesh sample() {
  PolygonMesh m;
  for (Vec3 p : {Vec3(0, 0, 0), Vec3(2, 0, 0), Vec3(2, 1, 0), Vec3(1, 1.5, 0), Vec3(0, 1, 0), Vec3(1, 0.5, 3)}) m.add_vertex(p);
  tools::Material brick;
  brick.name = "brick";
  brick.base_color = {0.7f, 0.3f, 0.2f, 1.0f};
  brick.texture_path = "textures/brick.png";
  const auto b = m.add_material(brick);
  m.add_face({0, 1, 2, 3, 4}, b);
  m.add_face({0, 5, 1});
  std::vector<tools::Vec2> uvs;
  for (std::size_t c = 0; c < m.corner_count(); ++c) uvs.push_back({0.1 * c, 1.0 - 0.1 * c});
  m.set_corner_uvs(uvs);
  return m;
}

}  // namespace

TEST(MeshBlob, RoundTripIsExact) {
  const PolygonMesh m = sample();
  const auto bytes = tools::encode_mesh_blob(m);
  const PolygonMesh back = tools::decode_mesh_blob(bytes);
  ASSERT_EQ(back.vertex_count(), m.vertex_count());
  ASSERT_EQ(back.face_count(), m.face_count());
  EXPECT_EQ(back.positions(), m.positions());
  EXPECT_EQ(back.corner_vertices(), m.corner_vertices());
  EXPECT_EQ(back.valence(0), 5u);
  EXPECT_EQ(back.materials()[back.face_material(0)].texture_path, "textures/brick.png");
  EXPECT_EQ(back.corner_uvs(), m.corner_uvs());
  EXPECT_EQ(tools::encode_mesh_blob(back), bytes) << "encoding is deterministic";
}

TEST(MeshBlob, EveryTruncationIsAClearError) {
  const auto bytes = tools::encode_mesh_blob(sample());
  for (std::size_t n = 0; n < bytes.size(); ++n) {
    try {
      (void)tools::decode_mesh_blob(std::span(bytes.data(), n));
      FAIL() << "truncated to " << n << " bytes decoded";
    } catch (const tools::MeshBlobError& e) {
      EXPECT_FALSE(std::string(e.what()).empty());
    }
  }
}

TEST(MeshBlob, RejectsCorruptContent) {
  auto bytes = tools::encode_mesh_blob(sample());
  auto bad_magic = bytes;
  bad_magic[0] = 'X';
  EXPECT_THROW((void)tools::decode_mesh_blob(bad_magic), tools::MeshBlobError);

  // A NaN coordinate in the first position (after 6 magic + 2 version + 8 + 8 + 4 + 1 bytes).
  auto nan = bytes;
  const double q = std::numeric_limits<double>::quiet_NaN();
  std::memcpy(nan.data() + 29, &q, sizeof q);
  EXPECT_THROW((void)tools::decode_mesh_blob(nan), tools::MeshBlobError);

  // A huge vertex count must fail before allocating.
  auto huge = bytes;
  const std::uint64_t n = ~0ull;
  std::memcpy(huge.data() + 8, &n, sizeof n);
  EXPECT_THROW((void)tools::decode_mesh_blob(huge), tools::MeshBlobError);

  auto trailing = bytes;
  trailing.push_back(0);
  EXPECT_THROW((void)tools::decode_mesh_blob(trailing), tools::MeshBlobError);
}

TEST(MeshBlob, ContentHashTellsMeshesApart) {
  const auto a = tools::encode_mesh_blob(sample());
  PolygonMesh other = sample();
  other.position(0).x += 1e-12;
  const auto b = tools::encode_mesh_blob(other);
  EXPECT_EQ(tools::content_hash(a), tools::content_hash(a));
  EXPECT_NE(tools::content_hash(a), tools::content_hash(b));
  EXPECT_EQ(tools::content_hash(a).size(), 64u);  // SHA-256
}

namespace {

// Little-endian bytes of an unsigned value, least significant first: the
// documented layout spelled out by shifts, whatever the host's byte order.
void little_endian(std::vector<std::uint8_t>& out, std::uint64_t value, int bytes) {
  for (int i = 0; i < bytes; ++i) out.push_back(static_cast<std::uint8_t>(value >> (8 * i)));
}

}  // namespace

TEST(MeshBlob, LayoutIsTheDocumentedLittleEndianBytes) {
  PolygonMesh m;
  m.add_vertex({0.0, 1.0, 2.0});
  m.add_vertex({-0.5, 0.0, 0.0});
  m.add_vertex({1.0, 1.0, -0.5});
  m.add_face({0, 1, 2});

  // IEEE 754 bit patterns, by hand.
  const std::uint64_t zero = 0, one = 0x3FF0000000000000, two = 0x4000000000000000, minus_half = 0xBFE0000000000000;
  const std::uint32_t f_point_eight = 0x3F4CCCCD, f_one = 0x3F800000;
  std::vector<std::uint8_t> expected{'A', 'C', 'M', 'E', 'S', 'H'};
  little_endian(expected, 1, 2);  // version
  little_endian(expected, 3, 8);  // vertices
  little_endian(expected, 1, 8);  // faces
  little_endian(expected, 1, 4);  // materials
  little_endian(expected, 0, 1);  // no uvs
  for (std::uint64_t bits : {zero, one, two, minus_half, zero, zero, one, one, minus_half}) little_endian(expected, bits, 8);
  little_endian(expected, 3, 4);  // valence
  for (std::uint64_t v : {0, 1, 2}) little_endian(expected, v, 4);
  little_endian(expected, 0, 4);  // face material
  little_endian(expected, 7, 4);
  for (char c : std::string("default")) expected.push_back(static_cast<std::uint8_t>(c));
  for (std::uint32_t bits : {f_point_eight, f_point_eight, f_point_eight, f_one}) little_endian(expected, bits, 4);
  little_endian(expected, 0, 4);  // no texture

  const std::vector<std::uint8_t> bytes = tools::encode_mesh_blob(m);
  EXPECT_EQ(bytes, expected);
  const PolygonMesh back = tools::decode_mesh_blob(expected);
  EXPECT_EQ(back.position(1), Vec3(-0.5, 0.0, 0.0));
  EXPECT_EQ(back.position(2), Vec3(1.0, 1.0, -0.5));
}
