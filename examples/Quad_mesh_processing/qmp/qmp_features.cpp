// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// The --features option of `qmp simplify` and `qmp remesh` (declared in qmp_common.h).

#include "qmp_common.h"

#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

std::size_t qmp::mark_features(Mesh& mesh, const std::string& spec, Feature_map ecm)
{
  for(auto e : edges(mesh)) put(ecm, e, false);
  if(spec == "none") return 0;
  if(spec.compare(0, 4, "auto") == 0)
  {
    double angle = 30.;
    if(spec.size() > 4)
    {
      if(spec[4] != ':') throw Usage_error("--features auto[:DEG]");
      char* end = nullptr;
      angle = std::strtod(spec.c_str() + 5, &end);
      if(*end != '\0' || !(angle > 0. && angle < 180.)) throw Usage_error("--features auto:DEG needs 0 < DEG < 180");
    }
    CGAL::Polygon_mesh_processing::detect_sharp_edges(mesh, angle, ecm);
  }
  else
  {
    std::ifstream in(spec);
    if(!in) throw Bad_input(spec + ": cannot open the feature file");
    std::map<std::pair<std::size_t, std::size_t>, Mesh::Edge_index> index;
    for(auto e : edges(mesh))
    {
      std::size_t a = std::size_t(source(e, mesh)), b = std::size_t(target(e, mesh));
      index[std::make_pair(std::min(a, b), std::max(a, b))] = e;
    }
    std::string line;
    std::size_t n = 0;
    while(std::getline(in, line))
    {
      if(line.empty() || line[0] == '#') continue;
      std::istringstream ls(line);
      long a, b;
      if(!(ls >> a >> b) || a < 0 || b < 0) throw Bad_input(spec + ": line '" + line + "' is not a pair of vertex indices");
      auto it = index.find(std::make_pair(std::size_t(std::min(a, b)), std::size_t(std::max(a, b))));
      if(it == index.end()) throw Bad_input(spec + ": (" + std::to_string(a) + ", " + std::to_string(b) + ") is not an edge of the mesh");
      put(ecm, it->second, true);
      ++n;
    }
  }
  std::size_t n = 0;
  for(auto e : edges(mesh)) n += get(ecm, e) ? 1 : 0;
  return n;
}

