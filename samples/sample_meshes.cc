// SPDX-License-Identifier: GPL-3.0-or-later
// Builders of the sample meshes.
#include "samples/sample_meshes.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>

#include "src/model/bounds.h"
#include "src/model/vertex_format.h"

namespace meshpress::samples {

std::size_t MeshBuilder::CornerHash::operator()(const Corner& c) const {
  std::uint32_t words[8];
  std::memcpy(words, c.position.data(), 12);
  std::memcpy(words + 3, c.normal.data(), 12);
  std::memcpy(words + 6, c.uv.data(), 8);
  std::uint64_t h = 0xCBF29CE484222325ull;
  for (std::uint32_t w : words) h = (h ^ w) * 0x100000001B3ull;
  return static_cast<std::size_t>(h ^ (h >> 29));
}

void MeshBuilder::Triangle(const Corner& a, const Corner& b, const Corner& c) {
  for (const Corner* corner : {&a, &b, &c}) {
    auto [it, added] = index_of_.emplace(*corner, static_cast<std::uint32_t>(vertices_.size()));
    if (added) vertices_.push_back(*corner);
    indices_.push_back(it->second);
  }
}

void MeshBuilder::Quad(const Corner& a, const Corner& b, const Corner& c, const Corner& d) {
  Triangle(a, b, c);
  Triangle(a, c, d);
}

void MeshBuilder::Finish(model::Asset& asset, const std::string& material) {
  model::SubMesh& sm = asset.submeshes.emplace_back();
  sm.material = material;
  sm.operation = model::kTriangleList;
  sm.index.is_32bit = vertices_.size() > 0xFFFF;
  sm.index.indices = std::move(indices_);
  model::VertexData& vd = sm.geometry.emplace();
  vd.vertex_count = static_cast<std::uint32_t>(vertices_.size());
  vd.elements = {{0, model::kFloat3, model::kPosition, 0, 0},
                 {0, model::kFloat3, model::kNormal, 12, 0},
                 {0, model::kFloat2, model::kTexCoord, 24, 0}};
  model::VertexBuffer& b = vd.buffers.emplace_back();
  b.bind_index = 0;
  b.vertex_size = 32;
  b.data.resize(vertices_.size() * 32);
  for (std::size_t i = 0; i < vertices_.size(); ++i) {
    std::uint8_t* p = b.data.data() + i * 32;
    std::memcpy(p, vertices_[i].position.data(), 12);
    std::memcpy(p + 12, vertices_[i].normal.data(), 12);
    std::memcpy(p + 24, vertices_[i].uv.data(), 8);
  }
  vertices_.clear();
  indices_.clear();
  index_of_.clear();
}

void FinishAsset(model::Asset& asset) {
  asset.bounds = model::ComputeBounds(asset, model::BoundsArithmetic::kDouble);
  auto& names = asset.submesh_names.emplace();
  for (std::size_t i = 0; i < asset.submeshes.size(); ++i)
    names.push_back({static_cast<std::uint16_t>(i), "part" + std::to_string(i)});
}

model::Asset GridBox(float sx, float sy, float sz, int n) {
  model::Asset asset;
  MeshBuilder mb;
  const float half[3] = {sx / 2, sy / 2, sz / 2};
  // Each face: normal axis, sign, and the two in-plane axes (u, v) ordered so that u x v
  // points along the outward normal.
  struct Face {
    int axis;
    float sign;
    int u, v;
  };
  const Face faces[6] = {{0, 1, 1, 2},  {0, -1, 2, 1}, {1, 1, 2, 0},
                         {1, -1, 0, 2}, {2, 1, 0, 1},  {2, -1, 1, 0}};
  for (const Face& f : faces) {
    auto corner = [&](int i, int j) {
      MeshBuilder::Corner c{};
      float s = static_cast<float>(i) / static_cast<float>(n);
      float t = static_cast<float>(j) / static_cast<float>(n);
      c.position[f.axis] = f.sign * half[f.axis];
      c.position[f.u] = -half[f.u] + s * 2 * half[f.u];
      c.position[f.v] = -half[f.v] + t * 2 * half[f.v];
      c.normal[f.axis] = f.sign;
      c.uv = {s, 1 - t};
      return c;
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        mb.Triangle(corner(i, j), corner(i + 1, j), corner(i + 1, j + 1));
        mb.Triangle(corner(i, j), corner(i + 1, j + 1), corner(i, j + 1));
      }
  }
  mb.Finish(asset, "GridBox/Grey");
  FinishAsset(asset);
  return asset;
}

}  // namespace meshpress::samples

namespace meshpress::samples {
namespace {

using Corner = MeshBuilder::Corner;

Corner MakeCorner(std::array<float, 3> p, std::array<float, 3> n, std::array<float, 2> uv) {
  Corner c{};
  c.position = p;
  c.normal = n;
  c.uv = uv;
  return c;
}

// Adds a b c, swapped to face along `facing`.
void FacingTriangle(MeshBuilder& mb, const Corner& a, const Corner& b, const Corner& c,
                    const std::array<double, 3>& facing) {
  double u[3], v[3];
  for (int k = 0; k < 3; ++k) {
    u[k] = double{b.position[k]} - a.position[k];
    v[k] = double{c.position[k]} - a.position[k];
  }
  double n[3] = {u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  if (n[0] * facing[0] + n[1] * facing[1] + n[2] * facing[2] >= 0)
    mb.Triangle(a, b, c);
  else
    mb.Triangle(a, c, b);
}

// Planar UV of a face with normal along `axis`: the other two coordinates scaled by 1/4
// (exact in binary, so the UVs are exactly affine in the stored positions).
std::array<float, 2> PlanarUv(const std::array<float, 3>& p, int axis) {
  return {p[(axis + 1) % 3] * 0.25f, p[(axis + 2) % 3] * 0.25f};
}

struct Hole {
  int i, j;
};

// One plate: nx x ny x nz cells of size c from `origin`, bolt holes in the given top cells.
void Plate(MeshBuilder& mb, std::array<float, 3> origin, int nx, int ny, int nz, float c,
           const std::vector<Hole>& holes) {
  auto at = [&](int i, int j, int l) {
    return std::array<float, 3>{origin[0] + static_cast<float>(i) * c,
                                origin[1] + static_cast<float>(j) * c,
                                origin[2] + static_cast<float>(l) * c};
  };
  std::vector<std::uint8_t> is_hole(static_cast<std::size_t>(nx * ny), 0);
  for (const Hole& h : holes) is_hole[static_cast<std::size_t>(h.j * nx + h.i)] = 1;
  const double kPi = 3.14159265358979323846;
  // Top (l = nz, +z) and bottom (l = 0, -z).
  for (int side = 0; side < 2; ++side) {
    int l = side == 0 ? nz : 0;
    float sz = side == 0 ? 1.0f : -1.0f;
    std::array<double, 3> facing{0, 0, sz};
    auto corner = [&](std::array<float, 3> p) { return MakeCorner(p, {0, 0, sz}, PlanarUv(p, 2)); };
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        Corner q[4] = {corner(at(i + 1, j + 1, l)), corner(at(i, j + 1, l)), corner(at(i, j, l)),
                       corner(at(i + 1, j, l))};  // at 45, 135, 225, 315 degrees
        if (!is_hole[static_cast<std::size_t>(j * nx + i)]) {
          FacingTriangle(mb, q[2], q[3], q[0], facing);
          FacingTriangle(mb, q[2], q[0], q[1], facing);
          continue;
        }
        std::array<float, 3> centre = at(i, j, l);
        centre[0] += c / 2;
        centre[1] += c / 2;
        Corner o[8];
        for (int k = 0; k < 8; ++k) {
          double th = (22.5 + 45.0 * k) * kPi / 180.0;
          std::array<float, 3> p = centre;
          p[0] += static_cast<float>(0.3 * c * std::cos(th));
          p[1] += static_cast<float>(0.3 * c * std::sin(th));
          o[k] = corner(p);
        }
        for (int m = 0; m < 4; ++m) {
          FacingTriangle(mb, o[2 * m], q[m], o[2 * m + 1], facing);
          FacingTriangle(mb, o[2 * m + 1], q[m], q[(m + 1) % 4], facing);
          FacingTriangle(mb, o[2 * m + 1], q[(m + 1) % 4], o[(2 * m + 2) % 8], facing);
        }
      }
  }
  // Sides: x = const (ny x nz cells) and y = const (nx x nz cells).
  for (int side = 0; side < 4; ++side) {
    int axis = side < 2 ? 0 : 1;
    bool high = side % 2 == 1;
    float sign = high ? 1.0f : -1.0f;
    std::array<float, 3> nrm{0, 0, 0};
    nrm[axis] = sign;
    std::array<double, 3> facing{nrm[0], nrm[1], nrm[2]};
    int na = axis == 0 ? ny : nx;
    for (int a = 0; a < na; ++a)
      for (int l = 0; l < nz; ++l) {
        auto p = [&](int da, int dl) {
          std::array<float, 3> q =
              axis == 0 ? at(high ? nx : 0, a + da, l + dl) : at(a + da, high ? ny : 0, l + dl);
          return MakeCorner(q, nrm, PlanarUv(q, axis));
        };
        FacingTriangle(mb, p(0, 0), p(1, 0), p(1, 1), facing);
        FacingTriangle(mb, p(0, 0), p(1, 1), p(0, 1), facing);
      }
  }
  // Hole walls: smooth-shaded octagonal prisms, one row of quads per cell layer.
  for (const Hole& h : holes) {
    std::array<float, 3> centre = at(h.i, h.j, 0);
    centre[0] += c / 2;
    centre[1] += c / 2;
    for (int k = 0; k < 8; ++k) {
      auto p = [&](int kk, int l) {
        double th = (22.5 + 45.0 * kk) * kPi / 180.0;
        std::array<float, 3> q = at(h.i, h.j, l);
        q[0] = centre[0] + static_cast<float>(0.3 * c * std::cos(th));
        q[1] = centre[1] + static_cast<float>(0.3 * c * std::sin(th));
        std::array<float, 3> n{static_cast<float>(-std::cos(th)), static_cast<float>(-std::sin(th)),
                               0};
        return MakeCorner(q, n, {static_cast<float>(kk) / 8.0f, q[2] * 0.25f});
      };
      double mid = (22.5 + 45.0 * (k + 0.5)) * kPi / 180.0;
      std::array<double, 3> facing{-std::cos(mid), -std::sin(mid), 0};
      for (int l = 0; l < nz; ++l) {
        FacingTriangle(mb, p(k, l), p(k + 1, l), p(k + 1, l + 1), facing);
        FacingTriangle(mb, p(k, l), p(k + 1, l + 1), p(k, l + 1), facing);
      }
    }
  }
}

}  // namespace

model::Asset Pyramid(int n) {
  model::Asset asset;
  MeshBuilder mb;
  const std::array<float, 3> base[4] = {{-1, -0.5f, 0}, {1, -0.5f, 0}, {1, 0.5f, 0}, {-1, 0.5f, 0}};
  const std::array<float, 3> apex = {0, 0, 1};
  const float fn = static_cast<float>(n);
  // Base, facing -z: n x n cells.
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j) {
      auto p = [&](int a, int b) {
        std::array<float, 3> q{-1 + 2 * static_cast<float>(a) / fn,
                               -0.5f + static_cast<float>(b) / fn, 0};
        return MakeCorner(q, {0, 0, -1}, {static_cast<float>(a) / fn, static_cast<float>(b) / fn});
      };
      FacingTriangle(mb, p(i, j), p(i + 1, j), p(i + 1, j + 1), {0, 0, -1});
      FacingTriangle(mb, p(i, j), p(i + 1, j + 1), p(i, j + 1), {0, 0, -1});
    }
  // Sides: triangle A B apex on the lattice A + i/n (B - A) + j/n (apex - A).
  for (int s = 0; s < 4; ++s) {
    const std::array<float, 3>&A = base[s], &B = base[(s + 1) % 4];
    double u[3], v[3];
    for (int k = 0; k < 3; ++k) {
      u[k] = double{B[k]} - A[k];
      v[k] = double{apex[k]} - A[k];
    }
    std::array<double, 3> nd{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2],
                             u[0] * v[1] - u[1] * v[0]};
    double len = std::sqrt(nd[0] * nd[0] + nd[1] * nd[1] + nd[2] * nd[2]);
    std::array<float, 3> nf{static_cast<float>(nd[0] / len), static_cast<float>(nd[1] / len),
                            static_cast<float>(nd[2] / len)};
    auto p = [&](int i, int j) {
      std::array<float, 3> q;
      for (int k = 0; k < 3; ++k)
        q[k] = A[k] + static_cast<float>(i) / fn * (B[k] - A[k]) +
               static_cast<float>(j) / fn * (apex[k] - A[k]);
      return MakeCorner(q, nf, {static_cast<float>(i) / fn, static_cast<float>(j) / fn});
    };
    for (int i = 0; i < n; ++i)
      for (int j = 0; i + j < n; ++j) {
        FacingTriangle(mb, p(i, j), p(i + 1, j), p(i, j + 1), nd);
        if (i + j + 1 < n) FacingTriangle(mb, p(i + 1, j), p(i + 1, j + 1), p(i, j + 1), nd);
      }
  }
  mb.Finish(asset, "Pyramid/Stone");
  FinishAsset(asset);
  return asset;
}

model::Asset Horseshoe() {
  model::Asset asset;
  MeshBuilder mb;
  for (int copy = 0; copy < 2; ++copy) {
    const float x0 = static_cast<float>(copy) * 2.0f;
    for (int i = 0; i < 5; ++i)
      for (int j = 0; j < 5; ++j) {
        if (i == 2 && j >= 2) continue;  // the notch of the U
        auto p = [&](int a, int b) {
          std::array<float, 3> q{x0 + 0.25f * static_cast<float>(a), 0.25f * static_cast<float>(b),
                                 0};
          return MakeCorner(q, {0, 0, 1}, PlanarUv(q, 2));
        };
        FacingTriangle(mb, p(i, j), p(i + 1, j), p(i + 1, j + 1), {0, 0, 1});
        FacingTriangle(mb, p(i, j), p(i + 1, j + 1), p(i, j + 1), {0, 0, 1});
      }
  }
  mb.Finish(asset, "Horseshoe/Iron");
  FinishAsset(asset);
  return asset;
}

model::Asset BogiePart(int scale) {
  model::Asset asset;
  MeshBuilder mb;
  const int s = std::max(scale, 1);
  const float c = 0.25f / static_cast<float>(s);
  auto holes = [&](std::vector<Hole> at) {
    for (Hole& h : at) {
      h.i = h.i * s + s / 2;
      h.j = h.j * s + s / 2;
    }
    return at;
  };
  Plate(mb, {0, 0, 0}, 40 * s, 10 * s, 2 * s, c, holes({{5, 4}, {34, 5}}));
  Plate(mb, {0, 4, 0}, 40 * s, 10 * s, 2 * s, c, holes({{5, 5}, {34, 4}}));
  Plate(mb, {0, 0, 2}, 40 * s, 12 * s, 2 * s, c, holes({{10, 3}, {20, 6}, {30, 8}}));
  mb.Finish(asset, "Bogie/Steel");
  FinishAsset(asset);
  return asset;
}

}  // namespace meshpress::samples
