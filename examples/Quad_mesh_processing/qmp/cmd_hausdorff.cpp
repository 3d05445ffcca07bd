// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// qmp hausdorff A B [--json] [--samples N] [--seed S]: symmetric Hausdorff error relative to A's bbox diagonal.

#include "qmp_common.h"

#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/internal/json.h>

#include <cstdio>
#include <iostream>

namespace QMP = CGAL::Quad_mesh_processing;

namespace qmp_cmd_hausdorff {

const char* const synopsis = "hausdorff A B [--json] [--samples N] [--seed S]";

int run(int argc, char** argv)
{
  qmp::Args args(argc, argv, { "--samples", "--seed" }, { "--json" });
  args.require_positional(2, 2, synopsis);
  const std::string fa = args.positional()[0], fb = args.positional()[1];
  const long samples = args.get_long("--samples", 100000);
  const long seed = args.get_long("--seed", 0);
  if(samples < 1) throw qmp::Usage_error("--samples must be positive");
  if(seed < 0) throw qmp::Usage_error("--seed must be non-negative");
  qmp::Mesh a, b;
  qmp::read_mesh(fa, a);
  qmp::read_mesh(fb, b);
  qmp::Timer timer;
  const QMP::Hausdorff_error h = QMP::hausdorff_error(a, b, std::size_t(samples), unsigned(seed));
  const double t = timer.seconds();
  char line[512];
  std::snprintf(line, sizeof(line), "hausdorff(%s, %s) = %.6g = %.6g d_B (d_B = %.6g) in %.2f s", fa.c_str(), fb.c_str(),
                h.symmetric, h.relative, h.bbox_diagonal, t);
  std::cerr << line << "\n";
  if(args.flag("--json"))
  {
    using QMP::internal::json_number;
    std::cout << "{\n  \"a\": " << qmp::json_string(fa) << ",\n  \"b\": " << qmp::json_string(fb)
              << ",\n  \"hausdorff\": {\n    \"relative\": " << json_number(h.relative)
              << ",\n    \"symmetric\": " << json_number(h.symmetric) << ",\n    \"a_to_b\": " << json_number(h.a_to_b)
              << ",\n    \"b_to_a\": " << json_number(h.b_to_a) << ",\n    \"bbox_diagonal\": "
              << json_number(h.bbox_diagonal) << ",\n    \"samples_per_mesh\": " << samples
              << "\n  },\n  \"time_seconds\": " << json_number(t) << "\n}\n";
  }
  return 0;
}

qmp::Register_command reg{ { "hausdorff", synopsis, &run } };

} // namespace qmp_cmd_hausdorff
