#include "content/builtin_buildings.hpp"

#include <cmath>
#include <numbers>

#include "content/primitives.hpp"

namespace content {

namespace {

using Index = PolygonMesh::Index;
constexpr double kPi = std::numbers::pi;

Index material(PolygonMesh& m, const char* name, float r, float g, float b) {
  tools::Material mat;
  mat.name = name;
  mat.base_color = {r, g, b, 1.0f};
  return m.add_material(mat);
}

struct Palette {
  Index stone, brick, roof, plaster, wood, metal, glass, copper, concrete;
  explicit Palette(PolygonMesh& m)
      : stone(material(m, "stone", 0.78f, 0.75f, 0.68f)),
        brick(material(m, "brick", 0.66f, 0.33f, 0.25f)),
        roof(material(m, "roof-tile", 0.55f, 0.22f, 0.16f)),
        plaster(material(m, "plaster", 0.93f, 0.90f, 0.82f)),
        wood(material(m, "wood", 0.50f, 0.34f, 0.20f)),
        metal(material(m, "steel", 0.45f, 0.47f, 0.50f)),
        glass(material(m, "glass", 0.45f, 0.62f, 0.72f)),
        copper(material(m, "copper-patina", 0.42f, 0.66f, 0.58f)),
        concrete(material(m, "concrete", 0.70f, 0.70f, 0.70f)) {}
};

BuiltinCut horizontal(double y) { return {{0, y, 0}, {0, 1, 0}, std::nullopt, std::nullopt}; }

BuiltinCut bounded(tools::Vec3 point, tools::Vec3 normal, tools::Vec3 up, double hw, double hh) {
  return {point, normal, up, tools::Vec2(hw, hh)};
}

// --- the buildings ---------------------------------------------------------

PolygonMesh domed_church() {
  PolygonMesh m;
  Palette p(m);
  add_box(m, {-12, 0, -5}, {12, 10, 5}, p.plaster);              // nave
  add_gable_roof(m, -12, 12, -5, 5, 10, 4, p.roof);
  add_box(m, {-4, 0, -11}, {4, 9, 11}, p.plaster);               // transept
  add_prism(m, regular_polygon(0, 0, 5.5, 16), 10, 15, p.stone); // drum
  add_dome(m, 0, 0, 15, 5.5, 16, 6, p.copper);
  add_prism(m, regular_polygon(0, 0, 1.2, 8), 20.5, 23, p.stone); // lantern
  add_frustum(m, regular_polygon(0, 0, 1.4, 8), 23, 24.5, 0.0, p.copper);
  return m;
}

PolygonMesh clock_tower() {
  PolygonMesh m;
  Palette p(m);
  add_box(m, {-4, 0, -4}, {4, 1.5, 4}, p.stone);      // plinth
  add_box(m, {-3, 1.5, -3}, {3, 24, 3}, p.brick);     // shaft
  add_box(m, {-3.6, 24, -3.6}, {3.6, 30, 3.6}, p.stone);  // clock stage
  for (int side = 0; side < 4; ++side) {                // clock faces
    const double a = side * 0.5 * kPi;
    const double cx = 3.6 * std::cos(a), cz = 3.6 * std::sin(a);
    const tools::Vec3 c(cx, 27, cz), out(std::cos(a), 0, std::sin(a));
    add_beam(m, c, c + 0.25 * out, 3.4, p.plaster);
  }
  add_box(m, {-3.2, 30, -3.2}, {3.2, 33, 3.2}, p.brick);  // belfry
  add_frustum(m, rectangle(0, 0, 3.4, 3.4), 33, 46, 0.0, p.copper);  // spire
  return m;
}

PolygonMesh triumphal_arch() {
  PolygonMesh m;
  Palette p(m);
  // Front profile (x, y): a block with a round-headed passage from the ground.
  std::vector<tools::Vec2> profile = {{-12, 0}, {-4, 0}, {-4, 9}};
  for (int i = 1; i < 16; ++i) {
    const double a = kPi - kPi * i / 16;
    profile.push_back({4 * std::cos(a), 9 + 4 * std::sin(a)});
  }
  for (auto q : std::vector<tools::Vec2>{{4, 9}, {4, 0}, {12, 0}, {12, 18}, {-12, 18}}) profile.push_back(q);
  add_extrusion_z(m, profile, -4, 4, p.stone);
  add_box(m, {-12.5, 18, -4.5}, {12.5, 19, 4.5}, p.stone);  // cornice
  add_box(m, {-11, 19, -3.5}, {11, 24, 3.5}, p.stone);      // attic
  for (double x : {-10.0, -6.0, 6.0, 10.0})                    // engaged columns
    add_prism(m, regular_polygon(x, 4.4, 0.7, 12), 0, 18, p.plaster);
  return m;
}

PolygonMesh colonnaded_temple() {
  PolygonMesh m;
  Palette p(m);
  add_box(m, {-13, 0, -8}, {13, 0.6, 8}, p.stone);  // stepped base
  add_box(m, {-12.4, 0.6, -7.4}, {12.4, 1.2, 7.4}, p.stone);
  add_box(m, {-11.8, 1.2, -6.8}, {11.8, 1.8, 6.8}, p.stone);
  for (int i = 0; i < 8; ++i)
    for (double z : {-6.0, 6.0}) add_prism(m, regular_polygon(-10.5 + 3.0 * i, z, 0.55, 12), 1.8, 10, p.plaster);
  for (int i = 1; i < 4; ++i)
    for (double x : {-10.5, 10.5}) add_prism(m, regular_polygon(x, -6.0 + 3.0 * i, 0.55, 12), 1.8, 10, p.plaster);
  add_box(m, {-7.5, 1.8, -4}, {7.5, 9.5, 4}, p.stone);  // cella
  add_box(m, {-11.8, 10, -6.8}, {11.8, 11.5, 6.8}, p.stone);  // entablature
  add_gable_roof(m, -11.8, 11.8, -6.8, 6.8, 11.5, 3, p.roof);
  return m;
}

PolygonMesh pagoda() {
  PolygonMesh m;
  Palette p(m);
  double y = 0, half = 5;
  add_box(m, {-6.5, 0, -6.5}, {6.5, 1, 6.5}, p.stone);
  y = 1;
  for (int tier = 0; tier < 5; ++tier) {
    add_box(m, {-half, y, -half}, {half, y + 3, half}, tier % 2 ? p.wood : p.plaster);
    y += 3;
    const double eave = half + 1.8;
    add_frustum(m, rectangle(0, 0, eave, eave), y, y + 1.2, (half * 0.8) / eave, p.roof);
    y += 1.2;
    half *= 0.82;
  }
  add_prism(m, regular_polygon(0, 0, 0.3, 8), y, y + 5, p.metal);  // finial
  return m;
}

PolygonMesh setback_skyscraper() {
  PolygonMesh m;
  Palette p(m);
  add_box(m, {-12, 0, -10}, {12, 6, 10}, p.stone);     // podium
  add_box(m, {-9, 6, -8}, {9, 40, 8}, p.glass);        // shaft
  add_box(m, {-7, 40, -6}, {7, 55, 6}, p.glass);       // first setback
  add_box(m, {-5, 55, -4}, {5, 65, 4}, p.concrete);    // second setback
  add_box(m, {-3, 65, -2.5}, {3, 70, 2.5}, p.concrete);
  add_frustum(m, regular_polygon(0, 0, 1.2, 8), 70, 84, 0.1, p.metal);  // spire
  return m;
}

PolygonMesh gabled_house() {
  PolygonMesh m;
  Palette p(m);
  add_box(m, {-5, 0, -4}, {5, 6, 4}, p.plaster);
  add_gable_roof(m, -5.6, 5.6, -4.6, 4.6, 6, 3.5, p.roof);
  add_box(m, {2, 7, -2}, {3, 10.5, -1}, p.brick);       // chimney
  add_box(m, {-1, 0, 4}, {1, 2.4, 4.3}, p.wood);        // door
  add_box(m, {-4, 0, -8}, {-1, 3, -4}, p.plaster);      // side porch
  return m;
}

PolygonMesh castle_keep() {
  PolygonMesh m;
  Palette p(m);
  add_box(m, {-8, 0, -8}, {8, 20, 8}, p.stone);
  add_crenellations(m, rectangle(0, 0, 8, 8), 20, 1.5, 1.0, p.stone);
  for (double x : {-8.0, 8.0})
    for (double z : {-8.0, 8.0}) {
      const Outline turret = regular_polygon(x, z, 2.5, 12);
      add_prism(m, turret, 0, 24, p.stone);
      add_crenellations(m, turret, 24, 1.2, 0.6, p.stone);
    }
  add_box(m, {-2, 0, 8}, {2, 5, 9}, p.wood);  // gate
  return m;
}

PolygonMesh lighthouse() {
  PolygonMesh m;
  Palette p(m);
  add_prism(m, regular_polygon(0, 0, 5, 8), 0, 2, p.stone);               // base
  add_frustum(m, regular_polygon(0, 0, 3.5, 8), 2, 26, 0.65, p.plaster);  // tapered tower
  add_prism(m, regular_polygon(0, 0, 3.4, 16), 26, 27, p.metal);          // gallery
  add_prism(m, regular_polygon(0, 0, 1.8, 16), 27, 30, p.glass);          // lantern
  add_dome(m, 0, 0, 30, 2.0, 16, 4, p.roof);
  return m;
}

PolygonMesh lattice_tower() {
  PolygonMesh m;
  Palette p(m);
  const double height = 60, base = 10, top = 2;
  const int levels = 8;
  auto corner = [&](int c, double t) {
    const double h = base + (top - base) * t;
    const double sx = (c == 0 || c == 3) ? -1 : 1, sz = c < 2 ? -1 : 1;
    return tools::Vec3(sx * h, 1.0 + (height - 1.0) * t, sz * h);
  };
  for (int c = 0; c < 4; ++c) {  // footings, so the tilted legs stand on the ground
    const tools::Vec3 f = corner(c, 0);
    add_box(m, {f.x - 1, 0, f.z - 1}, {f.x + 1, 1, f.z + 1}, p.concrete);
  }
  for (int c = 0; c < 4; ++c) add_beam(m, corner(c, 0), corner(c, 1), 0.6, p.metal);
  for (int l = 1; l <= levels; ++l) {
    const double t0 = double(l - 1) / levels, t1 = double(l) / levels;
    for (int c = 0; c < 4; ++c) {
      add_beam(m, corner(c, t1), corner((c + 1) % 4, t1), 0.35, p.metal);
      add_beam(m, corner(c, t0), corner((c + 1) % 4, t1), 0.25, p.metal);
    }
  }
  add_box(m, {-2.5, height, -2.5}, {2.5, height + 2, 2.5}, p.metal);  // platform
  add_prism(m, regular_polygon(0, 0, 0.3, 6), height + 2, height + 10, p.metal);
  return m;
}

PolygonMesh supermarket() {
  PolygonMesh m;
  Palette p(m);
  add_box(m, {-20, 0, -14}, {20, 7, 14}, p.concrete);
  add_box(m, {-20, 7, -14}, {20, 8.2, -13.6}, p.concrete);  // parapet, four sides
  add_box(m, {-20, 7, 13.6}, {20, 8.2, 14}, p.concrete);
  add_box(m, {-20, 7, -13.6}, {-19.6, 8.2, 13.6}, p.concrete);
  add_box(m, {19.6, 7, -13.6}, {20, 8.2, 13.6}, p.concrete);
  add_box(m, {-8, 0, 14}, {8, 4, 14.2}, p.glass);            // shop front
  add_box(m, {-10, 4, 14}, {10, 4.6, 18}, p.metal);          // canopy
  for (double x : {-9.5, 9.5}) add_box(m, {x - 0.25, 0, 17.5}, {x + 0.25, 4, 18}, p.metal);
  add_box(m, {-6, 7, -4}, {0, 9, 2}, p.metal);                // roof units
  add_box(m, {4, 7, -6}, {9, 8.5, -1}, p.metal);
  return m;
}

std::vector<BuiltinBuilding> make_buildings() {
  return {
      {"domed-church", "Domed church", "A basilica with a transept, a drum, a copper dome and a lantern.", domed_church,
       {horizontal(9.5), horizontal(14), bounded({0, 4.5, 7.5}, {0, 0, 1}, {0, 1, 0}, 4.5, 5)}},
      {"clock-tower", "Clock tower", "A brick shaft with a clock stage, a belfry and a pyramidal spire.", clock_tower,
       {horizontal(1), horizontal(23), horizontal(32)}},
      {"triumphal-arch", "Triumphal arch", "A round-headed arch with engaged columns and an attic.", triumphal_arch,
       {horizontal(17)}},
      {"colonnaded-temple", "Colonnaded temple", "A peripteral temple on a stepped base with a pediment roof.",
       colonnaded_temple, {horizontal(1.5), horizontal(10.7)}},
      {"pagoda", "Pagoda", "Five diminishing tiers with flared roofs and a finial.", pagoda,
       {horizontal(0.5), horizontal(11)}},
      {"setback-skyscraper", "Setback skyscraper", "A stone podium, a glass shaft and two setbacks under a spire.",
       setback_skyscraper, {horizontal(5), horizontal(39), horizontal(64)}},
      {"gabled-house", "Gabled house", "A plastered house with a gable roof, a chimney and a side porch.", gabled_house,
       {horizontal(6.5), bounded({-2.5, 1.5, -5}, {0, 0, -1}, {0, 1, 0}, 2, 2)}},
      {"castle-keep", "Castle keep", "A square keep with crenellations and four round corner turrets.", castle_keep,
       {horizontal(19), bounded({-9, 12.5, -9}, {-1, 0, -1}, {0, 1, 0}, 3.5, 13.5)}},
      {"lighthouse", "Lighthouse", "A tapered octagonal tower with a gallery, a lantern and a cap.", lighthouse,
       {horizontal(1.5), horizontal(25)}},
      {"lattice-tower", "Lattice tower", "A tapered steel lattice of legs and braces with a mast.", lattice_tower,
       {horizontal(33), horizontal(59)}},
      {"supermarket", "Supermarket", "A flat-roofed box with a parapet, a glazed front and a canopy.", supermarket,
       {horizontal(6.5), bounded({0, 2.3, 14.1}, {0, 0, 1}, {0, 1, 0}, 10.5, 2.5)}},
  };
}

}  // namespace

const std::vector<BuiltinBuilding>& builtin_buildings() {
  static const std::vector<BuiltinBuilding> buildings = make_buildings();
  return buildings;
}

const BuiltinBuilding* find_builtin_building(const std::string& name) {
  for (const BuiltinBuilding& b : builtin_buildings())
    if (b.name == name) return &b;
  return nullptr;
}

}  // namespace content
