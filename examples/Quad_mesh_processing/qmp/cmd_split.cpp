// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// qmp split IN OUT [--json]: one linear quad split (Catmull-Clark split without smoothing).

#include "qmp_common.h"

#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <cstdio>
#include <iostream>

namespace QMP = CGAL::Quad_mesh_processing;

namespace qmp_cmd_split {

const char* const synopsis = "split     IN OUT [--json]";

int run(int argc, char** argv)
{
  qmp::Args args(argc, argv, {}, { "--json" });
  args.require_positional(2, 2, synopsis);
  const std::string in = args.positional()[0], out = args.positional()[1];
  qmp::Mesh mesh;
  qmp::read_mesh(in, mesh);
  const QMP::Quad_mesh_statistics before = QMP::compute_statistics(mesh);
  qmp::Timer timer;
  const std::size_t quads = QMP::linear_quad_split(mesh);
  const double t = timer.seconds();
  qmp::write_mesh(out, mesh);
  const QMP::Quad_mesh_statistics after = QMP::compute_statistics(mesh);

  char line[512];
  std::snprintf(line, sizeof(line), "%s -> %s: %zu faces -> %zu quads in %.3f s, %.1f%% ideal interior valence",
                in.c_str(), out.c_str(), before.faces, quads, t, after.valence.percent_ideal);
  std::cerr << line << "\n";
  if(args.flag("--json"))
  {
    std::cout << "{\n  \"command\": \"split\",\n  \"input_file\": " << qmp::json_string(in)
              << ",\n  \"output_file\": " << qmp::json_string(out) << ",\n  \"time_seconds\": "
              << QMP::internal::json_number(t) << ",\n  \"input\": ";
    QMP::write_json(std::cout, before, "  ");
    std::cout << ",\n  \"output\": ";
    QMP::write_json(std::cout, after, "  ");
    std::cout << "\n}\n";
  }
  return 0;
}

qmp::Register_command reg{ { "split", synopsis, &run } };

} // namespace qmp_cmd_split
