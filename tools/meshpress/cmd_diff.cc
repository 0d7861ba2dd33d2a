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
    pipeline::DiffRequest request;
    request.a = Input(args->a, args->input);
    request.b = Input(args->b, args->input);
    if (args->tolerance >= 0) {
      request.options.tolerance = args->tolerance;
      request.options.relative = args->relative;
    }
    request.options.attribute_tolerance = args->attribute_tolerance;
    request.options.samples = args->samples;
    request.image_path = args->image;
    pipeline::DiffResult r = pipeline::Diff(request);
    if (r.compared) {
      if (args->json) {
        std::fputs(pipeline::DiffJson(args->a, args->b, r.report).c_str(), stdout);
      } else {
        PrintDiff(r.report);
      }
    }
    exit_code = Finish(r.outcome, ErrorExits::kAllInput);
    if (exit_code == kExitOk) exit_code = r.report.equivalent ? 0 : 1;
  });
}

}  // namespace meshpress::cli
