// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress diff A B`: structural and geometric comparison; exit 0 equivalent, 1 different,
// 2 error. Optional JSON report and before/after PNG.
#include <stb/stb_image_write.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <cstdio>

#include "src/base/file_io.h"
#include "src/base/json.h"
#include "src/diff/diff.h"
#include "src/diff/render.h"
#include "tools/meshpress/cli.h"

namespace meshpress::cli {
namespace {

void PngSink(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<std::uint8_t>*>(context);
  const auto* p = static_cast<const std::uint8_t*>(data);
  out->insert(out->end(), p, p + size);
}

std::string Vec(const diff::Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v[0], v[1], v[2]);
  return buf;
}

void JsonVec(JsonWriter& j, const char* key, const diff::Vec3& v) {
  j.BeginArray(key);
  for (double x : v) j.Double("", x);
  j.EndArray();
}

void PrintJson(const std::string& a, const std::string& b, const diff::DiffReport& r) {
  JsonWriter j;
  j.BeginObject();
  j.String("a", a);
  j.String("b", b);
  j.Bool("equivalent", r.equivalent);
  j.Bool("geometry_equivalent", r.geometry_equivalent);
  j.Double("tolerance", r.tolerance);
  j.Double("diagonal", r.diagonal);
  j.Double("hausdorff", r.hausdorff);
  j.Double("hausdorff_a_to_b", r.hausdorff_ab);
  j.Double("hausdorff_b_to_a", r.hausdorff_ba);
  j.Double("mean_a_to_b", r.mean_ab);
  j.Double("mean_b_to_a", r.mean_ba);
  j.Double("area_a", r.area_a);
  j.Double("area_b", r.area_b);
  JsonVec(j, "min_a", r.min_a);
  JsonVec(j, "max_a", r.max_a);
  JsonVec(j, "min_b", r.min_b);
  JsonVec(j, "max_b", r.max_b);
  if (r.volume_a)
    j.Double("volume_a", *r.volume_a);
  else
    j.Null("volume_a");
  if (r.volume_b)
    j.Double("volume_b", *r.volume_b);
  else
    j.Null("volume_b");
  j.Double("uv_deviation", r.uv);
  j.Double("normal_deviation", r.normal);
  j.Double("colour_deviation", r.colour);
  j.UInt("queries", r.queries);
  j.BeginObject("worst");
  j.Bool("found", r.worst.found);
  j.String("side", std::string(1, r.worst.side));
  j.UInt("submesh", r.worst.submesh);
  j.UInt("triangle", r.worst.triangle);
  JsonVec(j, "position", r.worst.position);
  j.Double("distance", r.worst.distance);
  j.EndObject();
  j.BeginArray("structure");
  for (const diff::StructuralChange& c : r.structure) {
    j.BeginObject();
    j.String("change", c.what);
    j.Bool("significant", c.significant);
    j.EndObject();
  }
  j.EndArray();
  j.BeginArray("submeshes");
  for (const diff::SubmeshDiff& s : r.submeshes) {
    j.BeginObject();
    j.String("material_a", s.material_a);
    j.String("material_b", s.material_b);
    j.UInt("triangles_a", s.triangles_a);
    j.UInt("triangles_b", s.triangles_b);
    j.Double("area_a", s.area_a);
    j.Double("area_b", s.area_b);
    j.Double("hausdorff", s.hausdorff);
    j.Double("uv_deviation", s.uv);
    j.Double("normal_deviation", s.normal);
    j.Double("colour_deviation", s.colour);
    j.EndObject();
  }
  j.EndArray();
  j.EndObject();
  std::fputs(j.str().c_str(), stdout);
}

void PrintText(const diff::DiffReport& r) {
  std::printf("%-22s %s\n", "result", r.equivalent ? "equivalent" : "different");
  std::printf("%-22s %.9g (tolerance %.3g, diagonal %.6g)\n", "hausdorff", r.hausdorff, r.tolerance,
              r.diagonal);
  std::printf("%-22s %.9g / %.9g\n", "mean A->B / B->A", r.mean_ab, r.mean_ba);
  std::printf("%-22s %.9g / %.9g\n", "area A / B", r.area_a, r.area_b);
  if (r.volume_a && r.volume_b)
    std::printf("%-22s %.9g / %.9g\n", "volume A / B", *r.volume_a, *r.volume_b);
  std::printf("%-22s uv %.3g, normal %.3g, colour %.3g\n", "attribute deviation", r.uv, r.normal,
              r.colour);
  if (r.worst.found && r.worst.distance > 0)
    std::printf("%-22s on %c, submesh %u, triangle %u, at %s\n", "worst point", r.worst.side,
                r.worst.submesh, r.worst.triangle, Vec(r.worst.position).c_str());
  for (const diff::StructuralChange& c : r.structure)
    std::printf("%-22s %s%s\n", "structure", c.what.c_str(),
                c.significant ? "" : " (informational)");
  for (std::size_t i = 0; i < r.submeshes.size(); ++i) {
    const diff::SubmeshDiff& s = r.submeshes[i];
    std::printf(
        "submesh %-14zu %-24s triangles %llu / %llu, hausdorff %.3g, uv %.3g, normal %.3g\n", i,
        (s.material_a.empty() ? s.material_b : s.material_a).c_str(),
        static_cast<unsigned long long>(s.triangles_a),
        static_cast<unsigned long long>(s.triangles_b), s.hausdorff, s.uv, s.normal);
  }
}

}  // namespace

void AddDiffCommand(CLI::App& app, int& exit_code) {
  struct Args {
    std::string a, b, image;
    bool json = false, relative = false;
    double tolerance = -1, attribute_tolerance = 1e-6;
    std::uint64_t samples = 200000;
    InputOptions input;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand("diff",
                                     "Compare two meshes: exit 0 when equivalent within the "
                                     "tolerance, 1 when different, 2 on error");
  cmd->add_option("A", args->a, "First mesh (the reference)")->required();
  cmd->add_option("B", args->b, "Second mesh")->required();
  cmd->add_flag("--json", args->json, "Machine-readable report");
  cmd->add_option("--tolerance", args->tolerance,
                  "Largest distance still equivalent, in model units (default: 1e-6 of A's "
                  "diagonal)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--relative", args->relative, "--tolerance is a fraction of A's diagonal");
  cmd->add_option("--attribute-tolerance", args->attribute_tolerance,
                  "Largest UV, normal or colour deviation still equivalent (default 1e-6)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--samples", args->samples, "Area-weighted samples per surface (default 200000)");
  cmd->add_option("--image", args->image, "Write a before/after/heat-map PNG");
  AddInputOptions(cmd, args->input);
  cmd->callback([args, &exit_code] {
    Diagnostics diag;
    Result<model::Asset> a = LoadAsset(args->a, diag, args->input);
    if (!a.ok()) {
      Fail(a.status(), true);
      exit_code = kExitInput;  // diff: every error is 2 (0 and 1 are its answers)
      return;
    }
    Result<model::Asset> b = LoadAsset(args->b, diag, args->input);
    if (!b.ok()) {
      Fail(b.status(), true);
      exit_code = kExitInput;
      return;
    }
    diff::DiffOptions o;
    if (args->tolerance >= 0) {
      o.tolerance = args->tolerance;
      o.relative = args->relative;
    }
    o.attribute_tolerance = args->attribute_tolerance;
    o.samples = args->samples;
    diff::DiffReport r = diff::Diff(*a, *b, o);
    if (args->json) {
      PrintJson(args->a, args->b, r);
    } else {
      PrintText(r);
    }
    if (!args->image.empty()) {
      diff::Image img = diff::RenderComparison(diff::BuildSurface(*a), diff::BuildSurface(*b));
      std::vector<std::uint8_t> png;
      if (stbi_write_png_to_func(&PngSink, &png, img.width, img.height, 3, img.rgb.data(),
                                 img.width * 3) == 0) {
        Fail(Status(ErrorCode::kIoError, "cannot encode the PNG"), false);
        exit_code = kExitInput;
        return;
      }
      Status s = WriteFileAtomic(args->image, png);
      if (!s.ok()) {
        Fail(s, false);
        exit_code = kExitInput;
        return;
      }
    }
    exit_code = r.equivalent ? 0 : 1;
  });
}

}  // namespace meshpress::cli
