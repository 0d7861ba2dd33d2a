// SPDX-License-Identifier: GPL-3.0-or-later
// Orthographic z-buffered triangle rasterizer with two-sided Lambert shading.
#include "src/diff/render.h"

#include <algorithm>
#include <cmath>

#include "src/diff/diff.h"

namespace meshpress::diff {
namespace {

struct View {
  int u, v, depth;    // axes: screen x, screen y (up), towards the viewer
  double su, sv, sd;  // signs
};

// front: x right, y up, +z towards the viewer; side: -z right, y up, +x towards the viewer;
// top: x right, -z up, +y towards the viewer.
constexpr View kViews[3] = {{0, 1, 2, 1, 1, 1}, {2, 1, 0, -1, 1, 1}, {0, 2, 1, 1, -1, 1}};

struct Panel {
  Image* img;
  int x0, y0, size;
  std::vector<double> zbuf;
};

void Heat(double t, std::uint8_t out[3]) {
  t = std::clamp(t, 0.0, 1.0);
  // blue -> cyan -> yellow -> red
  double r = std::clamp(2.0 * t - 0.5, 0.0, 1.0),
         g = std::clamp(1.5 - std::abs(2.0 * t - 1.0) * 1.5, 0.0, 1.0),
         b = std::clamp(1.0 - 2.0 * t, 0.0, 1.0);
  out[0] = static_cast<std::uint8_t>(std::lround(255 * r));
  out[1] = static_cast<std::uint8_t>(std::lround(255 * g));
  out[2] = static_cast<std::uint8_t>(std::lround(255 * b));
}

void Draw(const Surface& s, const View& view, const Vec3& centre, double scale, Panel& panel,
          const std::vector<std::array<double, 3>>* heat, double heat_max) {
  const double half = panel.size / 2.0;
  for (std::size_t t = 0; t < s.triangles.size(); ++t) {
    const SurfaceTriangle& tri = s.triangles[t];
    double px[3], py[3], pz[3];
    for (int k = 0; k < 3; ++k) {
      px[k] = half + view.su * (tri.p[k][view.u] - centre[view.u]) * scale;
      py[k] = half - view.sv * (tri.p[k][view.v] - centre[view.v]) * scale;
      pz[k] = view.sd * (tri.p[k][view.depth] - centre[view.depth]);
    }
    // Shade by the facet normal against the view direction (two-sided).
    Vec3 e1 = {tri.p[1][0] - tri.p[0][0], tri.p[1][1] - tri.p[0][1], tri.p[1][2] - tri.p[0][2]};
    Vec3 e2 = {tri.p[2][0] - tri.p[0][0], tri.p[2][1] - tri.p[0][1], tri.p[2][2] - tri.p[0][2]};
    Vec3 n = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2],
              e1[0] * e2[1] - e1[1] * e2[0]};
    double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
    double shade = len > 0 ? 0.35 + 0.65 * std::abs(n[view.depth]) / len : 0.35;
    double area = (px[1] - px[0]) * (py[2] - py[0]) - (px[2] - px[0]) * (py[1] - py[0]);
    if (std::abs(area) < 1e-12) continue;
    // Pixel distance to edge k is w_k * 2 area / |edge k|: the wireframe lines of the
    // before and after panels (so a merge is visible), 0.6 px either side.
    double edge_len[3];
    for (int k = 0; k < 3; ++k) {
      int i = (k + 1) % 3, j = (k + 2) % 3;
      edge_len[k] = std::hypot(px[j] - px[i], py[j] - py[i]);
    }
    int xmin = std::max(0, static_cast<int>(std::floor(std::min({px[0], px[1], px[2]}))));
    int xmax =
        std::min(panel.size - 1, static_cast<int>(std::ceil(std::max({px[0], px[1], px[2]}))));
    int ymin = std::max(0, static_cast<int>(std::floor(std::min({py[0], py[1], py[2]}))));
    int ymax =
        std::min(panel.size - 1, static_cast<int>(std::ceil(std::max({py[0], py[1], py[2]}))));
    for (int y = ymin; y <= ymax; ++y)
      for (int x = xmin; x <= xmax; ++x) {
        double cx = x + 0.5, cy = y + 0.5;
        double w0 = ((px[1] - cx) * (py[2] - cy) - (px[2] - cx) * (py[1] - cy)) / area;
        double w1 = ((px[2] - cx) * (py[0] - cy) - (px[0] - cx) * (py[2] - cy)) / area;
        double w2 = 1 - w0 - w1;
        if (w0 < 0 || w1 < 0 || w2 < 0) continue;
        double z = w0 * pz[0] + w1 * pz[1] + w2 * pz[2];
        double& zb = panel.zbuf[static_cast<std::size_t>(y) * panel.size + x];
        if (z <= zb) continue;
        zb = z;
        std::uint8_t c[3] = {170, 170, 175};
        const double w[3] = {w0, w1, w2};
        bool edge = false;
        for (int k = 0; k < 3; ++k)
          edge = edge || (edge_len[k] > 0 && w[k] * std::abs(area) / edge_len[k] < 0.6);
        if (edge && heat == nullptr) c[0] = c[1] = c[2] = 60;
        if (heat != nullptr) {
          const auto& h = (*heat)[t];
          double d = w0 * h[0] + w1 * h[1] + w2 * h[2];
          Heat(heat_max > 0 ? d / heat_max : 0, c);
        }
        std::uint8_t* p =
            panel.img->rgb.data() +
            (static_cast<std::size_t>(panel.y0 + y) * panel.img->width + panel.x0 + x) * 3;
        for (int k = 0; k < 3; ++k) p[k] = static_cast<std::uint8_t>(std::lround(c[k] * shade));
      }
  }
}

}  // namespace

Image RenderComparison(const Surface& a, const Surface& b, int panel) {
  Image img;
  img.width = 3 * panel;
  img.height = 3 * panel;
  img.rgb.assign(static_cast<std::size_t>(img.width) * img.height * 3, 255);
  Vec3 lo, hi;
  for (int k = 0; k < 3; ++k) {
    lo[k] = std::min(a.min[k], b.min[k]);
    hi[k] = std::max(a.max[k], b.max[k]);
  }
  Vec3 centre = {(lo[0] + hi[0]) / 2, (lo[1] + hi[1]) / 2, (lo[2] + hi[2]) / 2};
  std::vector<std::array<double, 3>> heat = CornerDistances(b, a);
  double heat_max = 0;
  for (const auto& h : heat) heat_max = std::max({heat_max, h[0], h[1], h[2]});
  for (int row = 0; row < 3; ++row) {
    const View& view = kViews[row];
    double extent = std::max({hi[view.u] - lo[view.u], hi[view.v] - lo[view.v], 1e-30});
    double scale = 0.9 * panel / extent;
    for (int col = 0; col < 3; ++col) {
      Panel p{&img, col * panel, row * panel, panel,
              std::vector<double>(static_cast<std::size_t>(panel) * panel, -INFINITY)};
      Draw(col == 0 ? a : b, view, centre, scale, p, col == 2 ? &heat : nullptr, heat_max);
    }
  }
  return img;
}

}  // namespace meshpress::diff
