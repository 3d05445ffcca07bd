// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.
//
// Constructed meshes shared by several test programs.

#ifndef QMP_TEST_FIXTURES_H
#define QMP_TEST_FIXTURES_H

#include "test_mesh_types.h"
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/repair_polygon_soup.h>
#include <map>
#include <set>
#include <utility>
#include <vector>

namespace qmp_test {

// The 2x2-per-face cube after merging one cube corner with the centre of one
// of its faces (23 quads, 25 vertices): the two polychords through that quad
// join into one that crosses itself in the quad diagonally opposite on the
// same face.
template <class Mesh>
void make_self_intersecting_cube(Mesh& m)
{
  SM cube;
  CGAL::Quad_mesh_processing::make_quad_cube(2, cube);
  Soup s = to_soup(cube);
  std::map<std::size_t, std::size_t> val;
  {
    std::set<std::pair<std::size_t, std::size_t>> es;
    for(const auto& F : s.faces)
      for(std::size_t i = 0; i < 4; ++i)
        es.insert(std::make_pair(std::min(F[i], F[(i + 1) % 4]), std::max(F[i], F[(i + 1) % 4])));
    for(const auto& e : es) { ++val[e.first]; ++val[e.second]; }
  }
  std::size_t q = 0, k = 0;
  for(q = 0; q < s.faces.size(); ++q)
  {
    for(k = 0; k < 4; ++k) if(val[s.faces[q][k]] == 3) break;
    if(k < 4) break;
  }
  const std::size_t corner = s.faces[q][k], centre = s.faces[q][(k + 2) % 4];
  s.faces.erase(s.faces.begin() + long(q));
  for(auto& F : s.faces) for(auto& i : F) if(i == centre) i = corner;
  std::vector<Point_3> pts;
  for(const auto& p : s.points) pts.push_back(Point_3(p[0], p[1], p[2]));
  CGAL::Polygon_mesh_processing::remove_isolated_points_in_polygon_soup(pts, s.faces);
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, s.faces, m);
}

} // namespace qmp_test

#endif // QMP_TEST_FIXTURES_H
