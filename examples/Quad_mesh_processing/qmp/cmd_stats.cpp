// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// qmp stats IN [--json]

#include "qmp_common.h"

#include <CGAL/Quad_mesh_processing/statistics.h>

#include <cstdio>
#include <iostream>

namespace QMP = CGAL::Quad_mesh_processing;

namespace qmp_cmd_stats {

const char* const synopsis = "stats     IN [--json]";

int run(int argc, char** argv)
{
  qmp::Args args(argc, argv, {}, { "--json" });
  args.require_positional(1, 1, synopsis);
  const std::string in = args.positional()[0];
  qmp::Mesh mesh;
  qmp::read_mesh(in, mesh);
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(mesh);

  char line[512];
  std::snprintf(line, sizeof(line),
                "%s: %zu vertices, %zu faces, %s, %.1f%% ideal interior valence (worst %zu), SJ min %.3f median %.3f, %zu polychords",
                in.c_str(), s.vertices, s.faces, s.quad_only ? "quad-only" : "not quad-only",
                s.valence.percent_ideal, s.valence.worst, s.scaled_jacobian.min, s.scaled_jacobian.median,
                s.polychords.count);
  std::cerr << line << "\n";
  if(args.flag("--json"))
  {
    QMP::write_json(std::cout, s);
    std::cout << "\n";
  }
  return 0;
}

qmp::Register_command reg{ { "stats", synopsis, &run } };

} // namespace qmp_cmd_stats
