// SPDX-License-Identifier: GPL-3.0-or-later
// `meshpress diff A B`: structural and geometric comparison; exit 0 equivalent, 1 different,
// 2 error. Optional JSON report and before/after PNG.
#include <CLI/CLI.hpp>
#include <cstdio>

#include "src/diff/diff.h"
#include "tools/meshpress/cli.h"
#include "tools/pipeline/report_json.h"

namespace meshpress::cli {
namespace {

std::string Vec(const diff::Vec3& v) {
  char buf[96];
  std::snprintf(buf, sizeof buf, "(%.9g, %.9g, %.9g)", v[0], v[1], v[2]);
  return buf;
}

void PrintDiff(const diff::DiffReport& r) {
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

void PrintSkeletonDiff(const diff::SkeletonDiffReport& r) {
  std::printf("%-22s %s\n", "result", r.equivalent ? "equivalent" : "different");
  auto deviation = [](const char* what, const diff::BoneDeviation& d, double tolerance) {
    std::printf("%-22s %.9g (tolerance %.3g)", what, d.value, tolerance);
    if (d.value > 0 && d.binding) std::printf(", bone '%s' in the binding pose", d.bone.c_str());
    if (d.value > 0 && !d.binding)
      std::printf(", bone '%s', animation '%s' at %.9g s", d.bone.c_str(), d.animation.c_str(),
                  d.time);
    std::printf("\n");
  };
  deviation("position", r.position, r.tolerance);
  deviation("orientation (rad)", r.orientation, r.orientation_tolerance);
  deviation("scale", r.scale, r.scale_tolerance);
  std::printf("%-22s %zu poses, extent %.6g\n", "sampled", r.samples, r.extent);
  for (const diff::StructuralChange& c : r.structure)
    std::printf("%-22s %s%s\n", "structure", c.what.c_str(),
                c.significant ? "" : " (informational)");
}

}  // namespace

void AddDiffCommand(CLI::App& app, int& exit_code) {
  struct Args {
    std::string a, b, image;
    bool json = false, relative = false;
    double tolerance = -1, attribute_tolerance = 1e-6, orientation_tolerance = 1e-6;
    std::uint64_t samples = 200000;
    InputOptions input;
  };
  auto args = std::make_shared<Args>();
  CLI::App* cmd = app.add_subcommand(
      "diff",
      "Compare two meshes, or two skeletons (structure and posed bones): exit 0 when "
      "equivalent within the tolerance, 1 when different, 2 on error");
  cmd->add_option("A", args->a, "First mesh or skeleton (the reference)")->required();
  cmd->add_option("B", args->b, "Second mesh or skeleton")->required();
  cmd->add_flag("--json", args->json, "Machine-readable report");
  cmd->add_option("--tolerance", args->tolerance,
                  "Largest distance still equivalent, in model units (default: 1e-6 of A's "
                  "diagonal; of skeletons: of the farthest bone's distance from the origin)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_flag("--relative", args->relative, "--tolerance is a fraction of A's diagonal");
  cmd->add_option("--attribute-tolerance", args->attribute_tolerance,
                  "Largest UV, normal or colour deviation still equivalent (default 1e-6)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--orientation-tolerance", args->orientation_tolerance,
                  "Skeletons: largest bone orientation difference still equivalent, in radians "
                  "(default 1e-6)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--samples", args->samples, "Area-weighted samples per surface (default 200000)");
  cmd->add_option("--image", args->image, "Write a before/after/heat-map PNG");
  AddInputOptions(cmd, args->input);
  cmd->callback([args, &exit_code] {
    pipeline::DiffRequest request;
    request.a = Input(args->a, args->input);
    request.b = Input(args->b, args->input);
    if (args->tolerance >= 0) {
      request.options.tolerance = request.skeleton_options.tolerance = args->tolerance;
      request.options.relative = request.skeleton_options.relative = args->relative;
    }
    request.skeleton_options.orientation_tolerance = args->orientation_tolerance;
    request.options.attribute_tolerance = args->attribute_tolerance;
    request.options.samples = args->samples;
    request.image_path = args->image;
    pipeline::DiffResult r = pipeline::Diff(request);
    if (r.compared) {
      if (r.skeletons && args->json)
        std::fputs(pipeline::SkeletonDiffJson(args->a, args->b, r.skeleton_report).c_str(), stdout);
      else if (r.skeletons)
        PrintSkeletonDiff(r.skeleton_report);
      else if (args->json)
        std::fputs(pipeline::DiffJson(args->a, args->b, r.report).c_str(), stdout);
      else
        PrintDiff(r.report);
    }
    exit_code = Finish(r.outcome, ErrorExits::kAllInput);
    if (exit_code == kExitOk) exit_code = r.equivalent() ? 0 : 1;
  });
}

}  // namespace meshpress::cli
