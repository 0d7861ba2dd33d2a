// SPDX-License-Identifier: GPL-3.0-or-later
// Web delivery (.drc, .glb, publish): what other decoders see in our files, cracks, exact
// plain glTF, the warnings for what the formats cannot carry, bad input.
#include <draco/compression/decode.h>
#include <draco/compression/expert_encode.h>
#include <draco/mesh/mesh.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "formats/draco/draco_mesh.h"
#include "formats/drc/drc.h"
#include "formats/gltf/gltf.h"
#include "formats/ogre_binary/ogre_binary.h"
#include "formats/registry.h"
#include "samples/sample_meshes.h"
#include "src/base/file_io.h"
#include "src/diff/diff.h"
#include "src/diff/web_error.h"
#include "src/merge/merge.h"
#include "src/model/vertex_format.h"
#include "tests/test_util.h"
#include "tools/pipeline/publish.h"

namespace meshpress {
namespace {

using testing::CorpusFile;
using testing::CorpusFiles;

using testing::TempDir;

model::Asset Load(const std::filesystem::path& path) {
  Diagnostics diag;
  std::vector<std::uint8_t> bytes = testing::ReadBytes(path);
  Result<model::Asset> a = formats::ReadAsset(path.string(), bytes, diag);
  EXPECT_TRUE(a.ok()) << path << ": " << a.status().ToString();
  return a.ok() ? *a : model::Asset{};
}

bool HasTriangles(const model::Asset& a) { return model::ComputeStats(a).triangles > 0; }

// The corpus meshes with triangles (models_lego is points only).
std::vector<std::filesystem::path> TriangleCorpus() {
  std::vector<std::filesystem::path> out;
  for (const auto& p : CorpusFiles("ogre"))
    if (HasTriangles(Load(p))) out.push_back(p);
  return out;
}

// Triangles with two corners at one position: Draco's encoder drops them (with a warning).
bool Degenerate(const diff::SurfaceTriangle& t) {
  return t.p[0] == t.p[1] || t.p[1] == t.p[2] || t.p[0] == t.p[2];
}

// Triangles per submesh that Draco keeps.
std::vector<std::uint64_t> DracoTriangles(const model::Asset& a) {
  std::vector<std::uint64_t> n(a.submeshes.size(), 0);
  for (const diff::SurfaceTriangle& t : diff::BuildSurface(a).triangles)
    if (!Degenerate(t)) ++n[t.submesh];
  return n;
}

std::uint64_t Sum(const std::vector<std::uint64_t>& v) {
  std::uint64_t s = 0;
  for (std::uint64_t x : v) s += x;
  return s;
}

struct Published {
  std::vector<std::uint8_t> bytes;
  pipeline::PublishReport report;
  Diagnostics diag;
};

Published PublishAs(const model::Asset& a, const std::string& ext,
                    pipeline::PublishOptions options = {}) {
  Published p;
  Result<std::vector<std::uint8_t>> r = pipeline::Publish(a, ext, options, p.diag, p.report);
  EXPECT_TRUE(r.ok()) << r.status().ToString();
  if (r.ok()) p.bytes = std::move(*r);
  return p;
}

model::Asset Optimized(model::Asset a) {
  Diagnostics diag;
  EXPECT_TRUE(merge::Optimize(a, {}, diag).ok());
  return a;
}

// Positions and faces of the binary little-endian PLY file draco_decoder writes, as a
// one-submesh Asset (floats exact, unlike its OBJ output's 6 decimals).
model::Asset ParsePly(const std::vector<std::uint8_t>& bytes, std::uint64_t* faces) {
  struct Property {
    std::string name, type, count_type;  // count_type set for lists
  };
  struct Element {
    std::string name;
    std::size_t count = 0;
    std::vector<Property> properties;
  };
  std::vector<Element> elements;
  std::size_t at = 0;
  for (;;) {
    const std::size_t eol = static_cast<std::size_t>(
        std::find(bytes.begin() + static_cast<std::ptrdiff_t>(at), bytes.end(), '\n') -
        bytes.begin());
    std::istringstream line(std::string(bytes.begin() + static_cast<std::ptrdiff_t>(at),
                                        bytes.begin() + static_cast<std::ptrdiff_t>(eol)));
    at = eol + 1;
    std::string word;
    line >> word;
    if (word == "end_header") break;
    if (word == "element") {
      Element& e = elements.emplace_back();
      line >> e.name >> e.count;
    } else if (word == "property") {
      Property pr;
      line >> pr.type;
      if (pr.type == "list") line >> pr.count_type >> pr.type;
      line >> pr.name;
      elements.back().properties.push_back(pr);
    }
  }
  auto size_of = [](const std::string& t) -> std::size_t {
    return t == "uchar" || t == "char"     ? 1
           : t == "short" || t == "ushort" ? 2
           : t == "double"                 ? 8
                                           : 4;
  };
  auto read = [&](const std::string& t) -> double {
    double v = 0;
    if (t == "float") {
      float f;
      std::memcpy(&f, bytes.data() + at, 4);
      v = f;
    } else if (t == "int") {
      std::int32_t i;
      std::memcpy(&i, bytes.data() + at, 4);
      v = i;
    } else if (t == "uint") {
      std::uint32_t i;
      std::memcpy(&i, bytes.data() + at, 4);
      v = i;
    } else if (t == "uchar") {
      v = bytes[at];
    } else {
      ADD_FAILURE() << "PLY type " << t;
    }
    at += size_of(t);
    return v;
  };
  std::vector<float> positions;
  std::vector<std::uint32_t> indices;
  *faces = 0;
  for (const Element& e : elements)
    for (std::size_t i = 0; i < e.count; ++i)
      for (const Property& pr : e.properties) {
        if (!pr.count_type.empty()) {
          const std::size_t n = static_cast<std::size_t>(read(pr.count_type));
          std::vector<double> values;
          for (std::size_t k = 0; k < n; ++k) values.push_back(read(pr.type));
          if (e.name == "face" && pr.name == "vertex_indices" && n == 3) {
            for (double v : values) indices.push_back(static_cast<std::uint32_t>(v));
            ++*faces;
          }
        } else {
          const double v = read(pr.type);
          if (e.name == "vertex" && (pr.name == "x" || pr.name == "y" || pr.name == "z"))
            positions.push_back(static_cast<float>(v));
        }
      }
  model::Asset a;
  model::SubMesh& sm = a.submeshes.emplace_back();
  model::VertexData& g = sm.geometry.emplace();
  g.vertex_count = static_cast<std::uint32_t>(positions.size() / 3);
  g.elements.push_back({0, model::kFloat3, model::kPosition, 0, 0});
  model::VertexBuffer& b = g.buffers.emplace_back();
  b.vertex_size = 12;
  b.data.resize(positions.size() * 4);
  std::memcpy(b.data.data(), positions.data(), b.data.size());
  sm.index.is_32bit = true;
  sm.index.indices = std::move(indices);
  return a;
}

// --- acceptance 1: draco_decoder decodes every .drc we write ---------------------------------

TEST(DracoDecoder, DecodesEveryCorpusDrcWithOurCountsWithinTheReportedError) {
  if (!testing::HaveProgram("draco_decoder")) GTEST_SKIP() << "draco_decoder not installed";
  TempDir dir;
  int checked = 0;
  for (const auto& path : TriangleCorpus()) {
    SCOPED_TRACE(path.filename().string());
    const model::Asset input = Load(path);
    Published p = PublishAs(input, ".drc");
    ASSERT_FALSE(p.bytes.empty());
    testing::WriteBytes(dir / "m.drc", p.bytes);
    testing::CommandResult r = testing::Run(
        {"draco_decoder", "-i", (dir / "m.drc").string(), "-o", (dir / "m.ply").string()});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    std::uint64_t faces = 0;
    const model::Asset decoded = ParsePly(testing::ReadBytes(dir / "m.ply"), &faces);
    EXPECT_EQ(faces, p.report.triangles);
    const model::Asset optimized = Optimized(input);
    const std::uint64_t all = model::ComputeStats(optimized).triangles,
                        kept = Sum(DracoTriangles(optimized));
    EXPECT_EQ(faces, kept);
    // Every triangle is there but the zero-area ones Draco drops, and those are warned.
    EXPECT_EQ(p.diag.Names("degenerate_triangles"), kept != all);
    // Positions: every decoded vertex within the requested error of an encoded one and back,
    // and the reported error is what we measure here from draco_decoder's output.
    const double deviation = diff::VertexDeviation(Optimized(input), decoded);
    EXPECT_LE(deviation, p.report.max_error_requested);
    EXPECT_EQ(deviation, p.report.vertex_deviation);
    EXPECT_GT(p.report.max_error_achieved, 0);  // quantization moved something
    ++checked;
  }
  EXPECT_GE(checked, 49);
}

// --- acceptance 4: no cracks -----------------------------------------------------------------

// For every position that two submeshes of `input` share, the decoded submeshes' nearest
// vertices must be bit-identical.
void ExpectSharedVerticesCoincide(const model::Asset& input, const model::Asset& decoded,
                                  double max_error, int* shared_checked) {
  const diff::Surface in = diff::BuildSurface(input), out = diff::BuildSurface(decoded);
  std::map<diff::Vec3, std::set<std::uint32_t>> submeshes_at;
  for (const auto& t : in.triangles)
    for (const auto& p : t.p) submeshes_at[p].insert(t.submesh);
  // Decoded corners per submesh, for a nearest search (small meshes: linear is fine).
  std::map<std::uint32_t, std::vector<diff::Vec3>> corners;
  for (const auto& t : out.triangles)
    for (const auto& p : t.p) corners[t.submesh].push_back(p);
  for (auto& [k, v] : corners) {
    std::sort(v.begin(), v.end());
    v.erase(std::unique(v.begin(), v.end()), v.end());
  }
  auto nearest = [&](std::uint32_t submesh, const diff::Vec3& q) {
    diff::Vec3 best{};
    double bd = INFINITY;
    for (const auto& p : corners[submesh]) {
      const double d = std::hypot(p[0] - q[0], p[1] - q[1], p[2] - q[2]);
      if (d < bd) {
        bd = d;
        best = p;
      }
    }
    EXPECT_LE(bd, max_error);
    return best;
  };
  for (const auto& [p, subs] : submeshes_at) {
    if (subs.size() < 2) continue;
    const diff::Vec3 first = nearest(*subs.begin(), p);
    for (std::uint32_t s : subs) {
      const diff::Vec3 other = nearest(s, p);
      ASSERT_EQ(first, other) << "crack at " << p[0] << " " << p[1] << " " << p[2]
                              << " between submeshes " << *subs.begin() << " and " << s;
    }
    ++*shared_checked;
  }
}

// Two materials on one awkwardly placed, finely cut surface: every edge between them is shared.
model::Asset TwoMaterialStrip() {
  model::Asset a;
  samples::MeshBuilder left, right;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j) {
      auto corner = [&](int x, int y) {
        const float fx = 0.0137f * static_cast<float>(x) + 101.3f;
        const float fy = 0.0291f * static_cast<float>(y) - 7.77f;
        const float fz = 0.3f * std::sin(0.2f * static_cast<float>(x + y));
        return samples::MeshBuilder::Corner{{fx, fy, fz}, {0, 0, 1}, {fx, fy}};
      };
      samples::MeshBuilder& b = (i + j) % 3 == 0 ? left : right;
      b.Quad(corner(i, j), corner(i + 1, j), corner(i + 1, j + 1), corner(i, j + 1));
    }
  left.Finish(a, "left");
  right.Finish(a, "right");
  samples::FinishAsset(a);
  return a;
}

TEST(NoCracks, VerticesSharedBetweenSubmeshesCoincideAfterDecoding) {
  std::vector<model::Asset> inputs = {
      TwoMaterialStrip(), Load(CorpusFile("ogre", "models_sibenik.mesh")),
      Load(CorpusFile("ogre", "PCZAppMedia_room_nxpxnypynzpz.mesh"))};
  for (const std::string ext : {".glb", ".drc"}) {
    int shared = 0;
    for (const model::Asset& input : inputs) {
      SCOPED_TRACE(ext);
      // No optimize: the vertex sets stay those of the input, so sharing is checked 1:1.
      Published p = PublishAs(input, ext, {.optimize = false});
      Diagnostics diag;
      Result<model::Asset> decoded =
          ext == ".glb" ? formats::gltf::Read(p.bytes, diag) : formats::drc::Read(p.bytes, diag);
      ASSERT_TRUE(decoded.ok()) << decoded.status().ToString();
      ExpectSharedVerticesCoincide(input, *decoded, p.report.max_error_requested, &shared);
    }
    EXPECT_GT(shared, 1000) << ext;  // the test saw real shared vertices
  }
}

// --- plain .glb: exact, and the texture origin right, read by an independent parser ---------

struct GlbJson {
  nlohmann::json json;
  std::vector<std::uint8_t> bin;
};

GlbJson SplitGlb(const std::vector<std::uint8_t>& glb) {
  auto u32 = [&](std::size_t at) {
    std::uint32_t v;
    std::memcpy(&v, glb.data() + at, 4);
    return v;
  };
  GlbJson g;
  const std::uint32_t json_len = u32(12);
  g.json = nlohmann::json::parse(glb.begin() + 20, glb.begin() + 20 + json_len);
  const std::size_t at = 20 + json_len;
  if (at + 8 <= glb.size()) g.bin.assign(glb.begin() + at + 8, glb.begin() + at + 8 + u32(at));
  return g;
}

std::vector<std::array<float, 2>> AccessorVec2(const GlbJson& g, int accessor) {
  const auto& acc = g.json["accessors"][accessor];
  const auto& view = g.json["bufferViews"][acc["bufferView"].get<int>()];
  EXPECT_EQ(acc["componentType"].get<int>(), 5126);
  const std::size_t offset =
      view.value("byteOffset", std::size_t{0}) + acc.value("byteOffset", std::size_t{0});
  const std::size_t stride = view.value("byteStride", std::size_t{8});
  std::vector<std::array<float, 2>> out(acc["count"].get<std::size_t>());
  for (std::size_t i = 0; i < out.size(); ++i)
    std::memcpy(out[i].data(), g.bin.data() + offset + i * stride, 8);
  return out;
}

TEST(PlainGlb, PositionsExactAndTextureCoordinatesAsOgreHasThem) {
  for (const char* name : {"models_tudorhouse.mesh", "models_ogrehead.mesh", "models_cube.mesh"}) {
    SCOPED_TRACE(name);
    const model::Asset input = Load(CorpusFile("ogre", name));
    Published p = PublishAs(input, ".glb", {.optimize = false, .draco = false});
    EXPECT_EQ(p.report.vertex_deviation, 0);
    EXPECT_EQ(p.report.hausdorff, 0);
    // Independent of Draco: the TEXCOORD_0 values in the file are the input's UVs (no flip).
    GlbJson g = SplitGlb(p.bytes);
    std::set<std::array<float, 2>> in_uv, file_uv;
    for (const model::SubMesh& sm : input.submeshes) {
      const model::VertexData* geo = input.GeometryOf(sm);
      const model::VertexElement* uv = geo->FindElement(model::kTexCoord, 0);
      ASSERT_NE(uv, nullptr);
      for (std::uint32_t i : sm.index.indices) {
        auto v = model::DecodeElement(uv->type, geo->ElementBytes(*uv, i));
        in_uv.insert({static_cast<float>(v[0]), static_cast<float>(v[1])});
      }
    }
    for (const auto& mesh : g.json["meshes"])
      for (const auto& prim : mesh["primitives"])
        for (const auto& uv : AccessorVec2(g, prim["attributes"]["TEXCOORD_0"].get<int>()))
          file_uv.insert(uv);
    EXPECT_EQ(in_uv, file_uv);
    EXPECT_FALSE(g.json.contains("extensionsUsed"));
  }
}

TEST(DracoGlb, AttributesWithinQuantizationAndNamesKept) {
  const model::Asset input = Load(CorpusFile("ogre", "models_sibenik.mesh"));
  Published p = PublishAs(input, ".glb", {.optimize = false});  // vertex for vertex
  GlbJson g = SplitGlb(p.bytes);
  EXPECT_EQ(g.json["extensionsRequired"][0], "KHR_draco_mesh_compression");
  Diagnostics diag;
  Result<model::Asset> decoded = formats::gltf::Read(p.bytes, diag);
  ASSERT_TRUE(decoded.ok());
  diff::DiffOptions d;
  d.tolerance = p.report.max_error_requested;
  d.relative = false;
  EXPECT_LE(diff::Diff(input, *decoded, d).hausdorff, p.report.max_error_requested);
  // UVs per vertex (the diff's matched-point UVs jump across seams once positions moved):
  // every input vertex has a decoded vertex of its submesh within the position error whose
  // UV is within 12-bit quantization of the submesh's UV range.
  const diff::Surface in = diff::BuildSurface(input), out = diff::BuildSurface(*decoded);
  std::size_t checked = 0;
  for (std::size_t s = 0; s < input.submeshes.size(); ++s) {
    if (!in.submeshes[s].has_uv) continue;
    double lo[2] = {INFINITY, INFINITY}, hi[2] = {-INFINITY, -INFINITY};
    for (const auto& uv : in.submeshes[s].uv)
      for (int k = 0; k < 2; ++k) {
        lo[k] = std::min(lo[k], uv[k]);
        hi[k] = std::max(hi[k], uv[k]);
      }
    const double step = std::max(hi[0] - lo[0], hi[1] - lo[1]) / 4095;
    // Decoded vertices of this submesh by position cell (cell = the position error).
    const double cell = p.report.max_error_requested;
    auto key = [&](const diff::Vec3& q) {
      return std::array<long long, 3>{static_cast<long long>(std::floor(q[0] / cell)),
                                      static_cast<long long>(std::floor(q[1] / cell)),
                                      static_cast<long long>(std::floor(q[2] / cell))};
    };
    std::map<std::array<long long, 3>, std::vector<std::pair<diff::Vec3, std::array<double, 2>>>>
        cells;
    for (const auto& t : out.triangles)
      if (t.submesh == s)
        for (int c = 0; c < 3; ++c)
          cells[key(t.p[c])].push_back({t.p[c], out.submeshes[s].uv[t.vertex[c]]});
    for (const auto& t : in.triangles) {
      if (t.submesh != s || Degenerate(t)) continue;  // (not encoded, warned)
      for (int c = 0; c < 3; ++c) {
        const auto uv = in.submeshes[s].uv[t.vertex[c]];
        const auto k = key(t.p[c]);
        double best = INFINITY;
        for (long long dx = -1; dx <= 1; ++dx)
          for (long long dy = -1; dy <= 1; ++dy)
            for (long long dz = -1; dz <= 1; ++dz) {
              auto it = cells.find({k[0] + dx, k[1] + dy, k[2] + dz});
              if (it == cells.end()) continue;
              for (const auto& [q, quv] : it->second)
                if (std::hypot(q[0] - t.p[c][0], q[1] - t.p[c][1], q[2] - t.p[c][2]) <= cell)
                  best = std::min(best,
                                  std::max(std::fabs(quv[0] - uv[0]), std::fabs(quv[1] - uv[1])));
            }
        ASSERT_LE(best, step) << "submesh " << s;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100000u);
  std::map<std::uint16_t, std::string> names;
  for (const model::SubMeshName& n : *input.submesh_names) names[n.index] = n.name;
  ASSERT_EQ(decoded->submeshes.size(), input.submeshes.size());
  for (std::size_t i = 0; i < input.submeshes.size(); ++i) {
    EXPECT_EQ(decoded->submeshes[i].material, input.submeshes[i].material);
    EXPECT_EQ(p.report.meshes[i].material, input.submeshes[i].material);
    EXPECT_EQ(p.report.meshes[i].name, names.at(static_cast<std::uint16_t>(i)));
  }
  // The POSITION accessors' bounds are the decoded ones, not the grid box.
  for (std::size_t i = 0; i < g.json["meshes"].size(); ++i) {
    const auto& acc =
        g.json["accessors"]
              [g.json["meshes"][i]["primitives"][0]["attributes"]["POSITION"].get<int>()];
    const diff::Surface s = diff::BuildSurface(*decoded);
    double lo = INFINITY;
    for (const auto& t : s.triangles)
      if (t.submesh == i)
        for (const auto& q : t.p) lo = std::min(lo, q[0]);
    EXPECT_EQ(static_cast<float>(acc["min"][0].get<double>()), static_cast<float>(lo));  // as float
  }
}

TEST(Drc, SubmeshesMaterialsAndNamesSurvive) {
  const model::Asset input = Optimized(Load(CorpusFile("ogre", "models_sibenik.mesh")));
  Published p = PublishAs(input, ".drc", {.optimize = false});
  Diagnostics diag;
  Result<model::Asset> decoded = formats::drc::Read(p.bytes, diag);
  ASSERT_TRUE(decoded.ok());
  ASSERT_EQ(decoded->submeshes.size(), input.submeshes.size());
  const std::vector<std::uint64_t> kept = DracoTriangles(input);
  for (std::size_t i = 0; i < input.submeshes.size(); ++i) {
    EXPECT_EQ(decoded->submeshes[i].material, input.submeshes[i].material);
    EXPECT_EQ(model::TriangleCount(decoded->submeshes[i], *decoded), kept[i]);
  }
  ASSERT_TRUE(decoded->submesh_names.has_value());
  EXPECT_EQ(decoded->submesh_names->size(), input.submeshes.size());
}

// `a` as exporters that do not weld write it: every corner its own vertex, and every float
// component of every second copy one ulp away, so exact deduplication cannot merge them back.
model::Asset Unwelded(const model::Asset& a) {
  model::Asset out = a;
  for (std::size_t s = 0; s < a.submeshes.size(); ++s) {
    const model::SubMesh& src = a.submeshes[s];
    const model::VertexData& g = *a.GeometryOf(src);
    model::SubMesh& sm = out.submeshes[s];
    model::VertexData copy;
    copy.elements = g.elements;
    copy.buffers = g.buffers;
    copy.vertex_count = static_cast<std::uint32_t>(src.index.indices.size());
    for (std::size_t b = 0; b < g.buffers.size(); ++b) {
      copy.buffers[b].data.clear();
      for (std::uint32_t v : src.index.indices) {
        const std::uint8_t* from =
            g.buffers[b].data.data() + std::size_t{v} * g.buffers[b].vertex_size;
        copy.buffers[b].data.insert(copy.buffers[b].data.end(), from,
                                    from + g.buffers[b].vertex_size);
      }
    }
    for (std::uint32_t c = 1; c < copy.vertex_count; c += 2)
      for (const model::VertexElement& e : copy.elements) {
        if (e.type > model::kFloat4) continue;
        float* f = reinterpret_cast<float*>(copy.ElementBytes(e, c));
        for (int k = 0; k <= e.type; ++k) f[k] = std::nextafter(f[k], INFINITY);
      }
    sm.use_shared_vertices = false;
    sm.geometry = std::move(copy);
    sm.index.is_32bit = true;
    for (std::uint32_t i = 0; i < sm.index.indices.size(); ++i) sm.index.indices[i] = i;
  }
  out.shared_geometry.reset();
  out.edge_lists.reset();
  out.lod.reset();
  return out;
}

// The positions of a Draco bitstream, decoded and sorted (the quantized mesh, whatever the
// point order).
std::vector<std::array<float, 3>> DecodedPositions(const std::vector<std::uint8_t>& bytes,
                                                   std::uint32_t* faces) {
  draco::DecoderBuffer in;
  in.Init(reinterpret_cast<const char*>(bytes.data()), bytes.size());
  auto mesh = draco::Decoder().DecodeMeshFromBuffer(&in);
  EXPECT_TRUE(mesh.ok());
  std::vector<std::array<float, 3>> out;
  if (!mesh.ok()) return out;
  *faces = mesh.value()->num_faces();
  const draco::PointAttribute* pos =
      mesh.value()->GetNamedAttribute(draco::GeometryAttribute::POSITION);
  for (std::uint32_t i = 0; i < mesh.value()->num_points(); ++i)
    pos->GetMappedValue(draco::PointIndex(i), out.emplace_back().data());
  std::sort(out.begin(), out.end());
  return out;
}

// Level 10 searches Draco's predictions: never larger than what Draco itself writes at speed
// 0 or 3, the same quantized mesh, and smaller somewhere in the corpus.
TEST(DracoEncode, SearchIsNeverLargerThanDracosOwnChoiceAndDecodesAlike) {
  std::size_t smaller = 0, primitives = 0;
  for (const auto& path : TriangleCorpus()) {
    SCOPED_TRACE(path.filename().string());
    const model::Asset asset = Load(path);
    Diagnostics diag;
    auto parts =
        formats::draco_io::ToDracoMeshes(asset, formats::draco_io::VOrigin::kAsIs, ".drc", diag);
    ASSERT_TRUE(parts.ok());
    for (formats::draco_io::SubmeshMesh& part : *parts) {
      formats::draco_io::Quantization q;
      q.position_bits = 14;
      draco::Mesh& mesh = *part.mesh;
      const draco::PointAttribute* pos = mesh.GetNamedAttribute(draco::GeometryAttribute::POSITION);
      float lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
      for (std::uint32_t v = 0; v < pos->size(); ++v) {
        float x[3];
        pos->GetValue(draco::AttributeValueIndex(v), x);
        for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], x[k]), hi[k] = std::max(hi[k], x[k]);
      }
      std::copy(lo, lo + 3, q.position_origin);
      q.position_range = std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2], 1e-6f});
      formats::draco_io::PrepareForEncoding(mesh, q);
      Result<formats::draco_io::Encoded> searched = formats::draco_io::Encode(mesh, q, 10);
      ASSERT_TRUE(searched.ok()) << searched.status().ToString();
      std::uint32_t searched_faces = 0;
      const auto searched_positions = DecodedPositions(searched->bytes, &searched_faces);
      EXPECT_EQ(searched_faces, searched->faces);
      ++primitives;
      for (int speed : {0, 3}) {
        draco::ExpertEncoder encoder(mesh);
        encoder.SetSpeedOptions(speed, speed);
        formats::draco_io::SetQuantization(encoder, mesh, q);
        draco::EncoderBuffer buffer;
        ASSERT_TRUE(encoder.EncodeToBuffer(&buffer).ok());
        EXPECT_LE(searched->bytes.size(), buffer.size()) << "speed " << speed;
        if (speed == 0 && searched->bytes.size() < buffer.size()) ++smaller;
        std::uint32_t faces = 0;
        EXPECT_EQ(DecodedPositions({buffer.data(), buffer.data() + buffer.size()}, &faces),
                  searched_positions);
        EXPECT_EQ(faces, searched_faces);
      }
    }
  }
  EXPECT_GT(smaller, 0u) << "of " << primitives << " primitives";
}

// Values that quantize to the same integers are stored once: an unwelded mesh whose copies
// differ by an ulp decodes to about the vertices of the welded one (a copy one ulp across a
// quantization step stays apart) and costs about its bytes.
TEST(DracoWeld, CornersEqualAfterQuantizationAreOnePoint) {
  for (const char* name : {"models_knot.mesh", "models_ShaderSystem.mesh"}) {
    SCOPED_TRACE(name);
    const model::Asset welded = Load(CorpusFile("ogre", name));
    const model::Asset unwelded = Unwelded(welded);
    ASSERT_EQ(model::ComputeStats(unwelded).triangles, model::ComputeStats(welded).triangles);
    for (const char* ext : {".drc", ".glb"}) {
      SCOPED_TRACE(ext);
      Published a = PublishAs(welded, ext, {.optimize = false});
      Published b = PublishAs(unwelded, ext, {.optimize = false});
      Diagnostics diag;
      Result<model::Asset> da = formats::ReadAsset(std::string("a") + ext, a.bytes, diag);
      Result<model::Asset> db = formats::ReadAsset(std::string("b") + ext, b.bytes, diag);
      ASSERT_TRUE(da.ok() && db.ok());
      const model::AssetStats sa = model::ComputeStats(*da), sb = model::ComputeStats(*db);
      EXPECT_EQ(sb.triangles, sa.triangles);
      EXPECT_LE(sb.vertices, sa.vertices * 105 / 100);
      EXPECT_LT(sb.vertices, model::ComputeStats(unwelded).vertices / 2);
      EXPECT_LE(b.bytes.size(), a.bytes.size() * 11 / 10);
      // The same surface: within the requested error of the input either way.
      EXPECT_LE(b.report.max_error_achieved, b.report.max_error_requested);
    }
  }
}

// Draco's bitstream has no tangent type: our .drc names the attribute, so that it reads back
// as tangents (not as an anonymous generic attribute the reader would skip).
TEST(Drc, TangentsReadBackAsTangents) {
  const model::Asset input = Load(CorpusFile("ogre", "models_ShaderSystem.mesh"));
  ASSERT_NE(input.submeshes[0].geometry->FindElement(model::kTangent), nullptr);
  Published p = PublishAs(input, ".drc", {.optimize = false});
  Diagnostics diag;
  Result<model::Asset> decoded = formats::drc::Read(p.bytes, diag);
  ASSERT_TRUE(decoded.ok());
  const model::VertexData& g = *decoded->GeometryOf(decoded->submeshes[0]);
  const model::VertexElement* t = g.FindElement(model::kTangent);
  ASSERT_NE(t, nullptr);
  // Unit-length directions after the 8-bit quantization, not zeros.
  for (std::uint32_t v = 0; v < g.vertex_count; ++v) {
    const std::array<double, 4> x = model::DecodeElement(t->type, g.ElementBytes(*t, v));
    EXPECT_NEAR(std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]), 1.0, 0.02) << v;
  }
}

// --- acceptance 5: one warning per part the writer cannot carry, --strict refuses -----------

std::size_t WarningsNaming(const Diagnostics& diag, const std::string& part) {
  return static_cast<std::size_t>(std::count_if(diag.warnings().begin(), diag.warnings().end(),
                                                [&](const Warning& w) { return w.part == part; }));
}

model::Asset WithMorphAnimation(model::Asset a) {
  model::Animation& anim = a.animations.emplace().emplace_back();
  anim.name = "wobble";
  anim.length = 1.0f;
  model::AnimationTrack& t = anim.tracks.emplace_back();
  t.type = 1;
  t.target = 1;
  const std::uint32_t n = a.submeshes[0].geometry->vertex_count;
  for (float time : {0.0f, 1.0f}) {
    model::Keyframe& k = t.keyframes.emplace_back();
    k.time = time;
    k.morph.assign(static_cast<std::size_t>(n) * 3, Float32(time));
  }
  return a;
}

model::Asset WithPointList(model::Asset a) {
  model::SubMesh points = a.submeshes[0];
  points.operation = model::kPointList;
  points.material = "points";
  a.submeshes.push_back(points);
  model::SubMesh lines = a.submeshes[0];
  lines.operation = model::kLineList;
  a.submeshes.push_back(lines);
  return a;
}

TEST(Warnings, OnePerPartTheWebFormatsCannotCarry) {
  struct Case {
    std::string part;
    model::Asset asset;
  };
  std::vector<Case> cases;
  cases.push_back({"skinning", Load(CorpusFile("ogre", "models_robot.mesh"))});
  cases.push_back({"poses", Load(CorpusFile("ogre", "models_facial.mesh"))});
  cases.push_back({"animations", Load(CorpusFile("ogre", "models_facial.mesh"))});
  cases.push_back({"lod", Load(CorpusFile("ogre", "models_ogrehead.mesh"))});
  cases.push_back({"edge_lists", Load(CorpusFile("ogre", "models_cube.mesh"))});
  cases.push_back({"animations", WithMorphAnimation(samples::Pyramid(2))});
  cases.push_back({"operation", WithPointList(samples::Pyramid(2))});
  for (const std::string ext : {".glb", ".drc"})
    for (const Case& c : cases) {
      SCOPED_TRACE(ext + " " + c.part);
      Published p = PublishAs(c.asset, ext, {.optimize = false});
      EXPECT_EQ(WarningsNaming(p.diag, c.part), 1u);
      EXPECT_TRUE(p.diag.HasLoss());
    }
  // A mesh the formats carry whole warns nothing.
  Published clean = PublishAs(samples::BogiePart(), ".glb");
  EXPECT_TRUE(clean.diag.warnings().empty()) << clean.diag.warnings()[0].message;
}

TEST(Warnings, StrictRefusesAndWritesNothing) {
  TempDir dir;
  const std::string in = CorpusFile("ogre", "models_robot.mesh").string();
  for (const char* out : {"robot.glb", "robot.drc"}) {
    testing::CommandResult r =
        testing::Run({testing::MeshpressBinary(), "publish", in, (dir / out).string(), "--strict"});
    EXPECT_EQ(r.exit_code, 5) << r.err;
    EXPECT_NE(r.err.find("[skinning]"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir / out));
    r = testing::Run({testing::MeshpressBinary(), "publish", in, (dir / out).string(), "--report",
                      (dir / "r.json").string()});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    const nlohmann::json report = nlohmann::json::parse(testing::ReadText(dir / "r.json"));
    EXPECT_EQ(report["triangles"].get<std::uint64_t>(),
              model::ComputeStats(Optimized(Load(in))).triangles);
    EXPECT_LE(report["max_error_achieved"].get<double>(),
              report["max_error_requested"].get<double>());
  }
}

// --- other tools' .glb files read (diff takes .glb) ------------------------------------------

TEST(GlbReader, ReadsWhatAssimpAndDracoTranscoderWrite) {
  if (!testing::HaveProgram("assimp")) GTEST_SKIP() << "assimp not installed";
  TempDir dir;
  const auto in = CorpusFile("ogre", "models_tudorhouse.mesh");
  // assimp reads Ogre meshes up to v1.8.
  testing::CommandResult r = testing::Run({testing::MeshpressBinary(), "convert", in.string(),
                                           (dir / "v18.mesh").string(), "--format-version", "1.8"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  r = testing::Run({"assimp", "export", (dir / "v18.mesh").string(), (dir / "a.glb").string()});
  ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
  const model::Asset input = Load(in);
  model::Asset assimp = Load(dir / "a.glb");
  EXPECT_EQ(model::ComputeStats(assimp).triangles, model::ComputeStats(input).triangles);
  diff::DiffOptions d;
  EXPECT_LE(diff::Diff(input, assimp, d).hausdorff, 1e-6 * diff::BuildSurface(input).diagonal());
  if (testing::HaveProgram("draco_transcoder")) {
    r = testing::Run(
        {"draco_transcoder", "-i", (dir / "a.glb").string(), "-o", (dir / "t.glb").string()});
    ASSERT_EQ(r.exit_code, 0) << r.out << r.err;
    model::Asset transcoded = Load(dir / "t.glb");
    EXPECT_EQ(model::ComputeStats(transcoded).triangles, model::ComputeStats(input).triangles);
  }
  // `diff` takes .glb: same geometry and UVs (assimp names the material itself: exit 1).
  r = testing::Run(
      {testing::MeshpressBinary(), "diff", "--json", in.string(), (dir / "a.glb").string()});
  EXPECT_EQ(r.exit_code, 1) << r.out << r.err;
  const nlohmann::json report = nlohmann::json::parse(r.out);
  EXPECT_EQ(report.at("hausdorff").get<double>(), 0) << r.out;
  EXPECT_EQ(report.at("uv_deviation").get<double>(), 0) << r.out;
}

// --- bad input -------------------------------------------------------------------------------

TEST(BadInput, TruncatedAndCorruptedWebFilesAreErrorsNotCrashes) {
  const model::Asset input = Load(CorpusFile("ogre", "models_ninja.mesh"));
  for (const std::string ext : {".glb", ".drc"}) {
    Published p = PublishAs(input, ext);
    const std::vector<std::uint8_t>& bytes = p.bytes;
    int errors = 0;
    for (std::size_t len = 0; len < bytes.size();
         len += std::max<std::size_t>(1, bytes.size() / 97)) {
      std::vector<std::uint8_t> cut(bytes.begin(),
                                    bytes.begin() + static_cast<std::ptrdiff_t>(len));
      Diagnostics diag;
      Result<model::Asset> a =
          ext == ".glb" ? formats::gltf::Read(cut, diag) : formats::drc::Read(cut, diag);
      if (!a.ok()) {
        ++errors;
        EXPECT_EQ(a.status().code(), ErrorCode::kInvalidInput);
      }
    }
    EXPECT_GT(errors, 90) << ext;  // nearly every prefix is an error (none crashed)
    std::vector<std::uint8_t> flipped = bytes;
    for (std::size_t i = 16; i < flipped.size(); i += 7) flipped[i] ^= 0x5A;
    Diagnostics diag;
    (void)(ext == ".glb" ? formats::gltf::Read(flipped, diag) : formats::drc::Read(flipped, diag));
  }
  // What Draco's glTF decoder would follow blindly (fuzzing found it reading out of bounds):
  // refused by our checks first.
  Published plain = PublishAs(input, ".glb", {.draco = false});
  Published draco = PublishAs(input, ".glb");
  auto read_edited = [&](const std::function<void(GlbJson&)>& edit,
                         const std::vector<std::uint8_t>* from = nullptr) {
    GlbJson g = SplitGlb(from ? *from : plain.bytes);
    edit(g);
    std::string json = g.json.dump();
    while (json.size() % 4) json += ' ';
    std::string out;
    auto put = [&](std::uint32_t v) { out.append(reinterpret_cast<const char*>(&v), 4); };
    out += "glTF";
    put(2);
    put(static_cast<std::uint32_t>(20 + json.size() + 8 + g.bin.size()));
    put(static_cast<std::uint32_t>(json.size()));
    out += "JSON";
    out += json;
    put(static_cast<std::uint32_t>(g.bin.size()));
    out.append("BIN\0", 4);
    out.append(g.bin.begin(), g.bin.end());
    const std::vector<std::uint8_t> glb(out.begin(), out.end());
    Diagnostics diag;
    return formats::gltf::Read(glb, diag);
  };
  auto rejected = [&](const std::string& what, const std::function<void(GlbJson&)>& edit,
                      const std::vector<std::uint8_t>* from = nullptr) {
    Result<model::Asset> a = read_edited(edit, from);
    EXPECT_FALSE(a.ok()) << what;
    if (!a.ok()) {
      EXPECT_EQ(a.status().code(), ErrorCode::kInvalidInput) << what;
    }
  };
  // Control: the file repacked unchanged reads (so each rejection is the edit's doing).
  EXPECT_TRUE(read_edited([](GlbJson&) {}).ok());
  rejected("index beyond the vertices", [](GlbJson& g) {
    const auto& acc =
        g.json["accessors"][g.json["meshes"][0]["primitives"][0]["indices"].get<int>()];
    const std::size_t at =
        g.json["bufferViews"][acc["bufferView"].get<int>()].value("byteOffset", 0);
    g.bin[at] = 0xFF;
    g.bin[at + 1] = 0xFF;
  });
  rejected("node cycle", [](GlbJson& g) {
    g.json["nodes"][0]["children"] = {1};
    g.json["nodes"][1]["children"] = {0};
  });
  rejected("external buffer", [](GlbJson& g) { g.json["buffers"][0]["uri"] = "../../etc/passwd"; });
  rejected("view past its buffer",
           [](GlbJson& g) { g.json["bufferViews"][0]["byteLength"] = 1u << 30; });
  rejected("accessor past its view",
           [](GlbJson& g) { g.json["accessors"][1]["count"] = 1u << 20; });
  rejected("attribute index", [](GlbJson& g) {
    g.json["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 9999;
  });
  rejected("wrong JSON type", [](GlbJson& g) { g.json["accessors"][0]["type"] = 7; });
  // Compressed primitives: tinygltf, inside Draco's glTF decoder, dereferenced a missing Draco
  // attribute (fuzzing found it) and sizes the decoded data from the accessors.
  EXPECT_TRUE(read_edited([](GlbJson&) {}, &draco.bytes).ok());
  auto draco_ext = [](GlbJson& g) -> nlohmann::json& {
    return g.json["meshes"][0]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"];
  };
  auto accessor_of = [](GlbJson& g, const char* name) -> nlohmann::json& {
    return g.json["accessors"][g.json["meshes"][0]["primitives"][0]["attributes"][name].get<int>()];
  };
  rejected(
      "Draco attribute id the bitstream lacks",
      [&](GlbJson& g) { draco_ext(g)["attributes"]["POSITION"] = 77; }, &draco.bytes);
  rejected(
      "Draco attribute not among the primitive's",
      [&](GlbJson& g) { draco_ext(g)["attributes"]["TEXCOORD_5"] = 0; }, &draco.bytes);
  rejected(
      "Draco accessor's type", [&](GlbJson& g) { accessor_of(g, "POSITION")["type"] = "VEC4"; },
      &draco.bytes);
  rejected(
      "Draco accessor's component size",
      [&](GlbJson& g) { accessor_of(g, "NORMAL")["componentType"] = 5121; }, &draco.bytes);
  rejected(
      "Draco indices too narrow",
      [&](GlbJson& g) {
        ASSERT_GT(accessor_of(g, "POSITION")["count"].get<int>(), 256);
        g.json["accessors"][g.json["meshes"][0]["primitives"][0]["indices"].get<int>()]
              ["componentType"] = 5121;
      },
      &draco.bytes);
  rejected(
      "two primitives on one Draco view",
      [&](GlbJson& g) {
        ASSERT_GE(g.json["meshes"].size(), 2u);
        g.json["meshes"][1]["primitives"][0]["extensions"]["KHR_draco_mesh_compression"]
              ["bufferView"] = draco_ext(g)["bufferView"];
      },
      &draco.bytes);
  rejected(
      "Draco bitstream that does not decode",
      [&](GlbJson& g) {
        const auto& view = g.json["bufferViews"][draco_ext(g)["bufferView"].get<int>()];
        g.bin[view.value("byteOffset", std::size_t{0})] ^= 0xFF;  // the "DRACO" magic
      },
      &draco.bytes);

  TempDir dir;
  testing::WriteBytes(dir / "bad.glb", {'g', 'l', 'T', 'F', 2, 0, 0, 0, 9, 9});
  testing::CommandResult r = testing::Run({testing::MeshpressBinary(), "publish",
                                           (dir / "bad.glb").string(), (dir / "out.drc").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.drc"));
}

}  // namespace
}  // namespace meshpress
