// SPDX-License-Identifier: GPL-3.0-or-later
//
// The core on CGAL's data set (libcgal-demo): statistics of cube_quad.off and
// of the linear quad split of fandisk.off and elephant.off, against values
// computed independently from the raw OFF files; Surface_mesh and Polyhedron_3 agree.

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/linear_quad_split.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <CGAL/Polygon_mesh_processing/IO/polygon_mesh_io.h>
#include <CGAL/Polygon_mesh_processing/detect_features.h>

#include <cstdlib>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

std::string data_dir()
{
  const char* d = std::getenv("QMP_CGAL_DATA_DIR");
  return d ? std::string(d) : std::string();
}

// Builds the split soup of a soup independently: corner, edge point, face point, edge point.
Soup split_soup(const Soup& in)
{
  Soup out = in;
  std::map<std::pair<std::size_t, std::size_t>, std::size_t> mid;
  out.faces.clear();
  for(const auto& F : in.faces)
  {
    const std::size_t d = F.size();
    std::array<double, 3> c = { 0, 0, 0 };
    for(auto i : F) for(int k = 0; k < 3; ++k) c[k] += in.points[i][k] / double(d);
    const std::size_t ci = out.points.size();
    out.points.push_back(c);
    auto m = [&](std::size_t a, std::size_t b) {
      const auto key = std::make_pair(std::min(a, b), std::max(a, b));
      auto it = mid.find(key);
      if(it != mid.end()) return it->second;
      std::array<double, 3> p;
      for(int k = 0; k < 3; ++k) p[k] = 0.5 * (in.points[a][k] + in.points[b][k]);
      out.points.push_back(p);
      return mid[key] = out.points.size() - 1;
    };
    for(std::size_t i = 0; i < d; ++i)
      out.faces.push_back({ F[i], m(F[i], F[(i + 1) % d]), ci, m(F[(i + d - 1) % d], F[i]) });
  }
  return out;
}

template <class Mesh>
QMP::Quad_mesh_statistics split_file(const std::string& file, const std::string& what, std::size_t* features = nullptr)
{
  Mesh m;
  QMP_EXPECT(CGAL::IO::read_polygon_mesh(file, m), what << ": cannot read " << file);
  auto ecm = get(CGAL::dynamic_edge_property_t<bool>(), m);
  for(auto e : edges(m)) put(ecm, e, false);
  CGAL::Polygon_mesh_processing::detect_sharp_edges(m, 30., ecm);
  std::size_t before = 0;
  for(auto e : edges(m)) before += get(ecm, e) ? 1 : 0;
  QMP::linear_quad_split(m, CGAL::parameters::edge_is_constrained_map(ecm));
  std::size_t after = 0;
  for(auto e : edges(m)) after += get(ecm, e) ? 1 : 0;
  QMP_EXPECT_EQ(after, 2 * before, what << ": feature edges are split in halves");
  if(features) *features = before;
  const QMP::Mesh_validity v = QMP::check_mesh_validity(m);
  QMP_EXPECT(v.is_valid_quad_mesh(), what << ": " << v.first_problem());
  return QMP::compute_statistics(m);
}

void test_cube_quad(const std::string& dir)
{
  const std::string file = dir + "/meshes/cube_quad.off";
  Soup soup;
  QMP_EXPECT(read_off(file, soup), "read " << file);
  const Independent_stats r = independent_stats(soup);
  SM m;
  QMP_EXPECT(CGAL::IO::read_polygon_mesh(file, m), file);
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  expect_same_statistics(s, r, "cube_quad.off");
  QMP_EXPECT_EQ(s.faces, std::size_t(6), "cube_quad");
  QMP_EXPECT_EQ(s.valence.extraordinary, std::size_t(8), "cube_quad");
  QMP_EXPECT_EQ(s.polychords.count, std::size_t(3), "cube_quad");
  QMP_EXPECT_NEAR(s.scaled_jacobian.min, 1., 1e-12, "cube_quad is a cube");
}

void test_split_data(const std::string& dir, const std::string& name)
{
  const std::string file = dir + "/meshes/" + name;
  Soup soup;
  QMP_EXPECT(read_off(file, soup), "read " << file);
  const Independent_stats tri = independent_stats(soup);
  const Independent_stats r = independent_stats(split_soup(soup));
  std::size_t sum_deg = 0;
  for(const auto& F : soup.faces) sum_deg += F.size();
  std::size_t f_sm = 0;
  const QMP::Quad_mesh_statistics s = split_file<SM>(file, name + " on Surface_mesh", &f_sm);
  expect_same_statistics(s, r, name + " split on Surface_mesh");
  QMP_EXPECT_EQ(s.faces, sum_deg, name);
  QMP_EXPECT_EQ(s.vertices, tri.vertices + tri.edges + tri.faces, name);
  QMP_EXPECT(s.quad_only, name);
#ifndef QMP_TEST_SURFACE_MESH_ONLY
  std::size_t f_ph = 0;
  const QMP::Quad_mesh_statistics p = split_file<Polyhedron>(file, name + " on Polyhedron_3", &f_ph);
  expect_same_statistics(p, r, name + " split on Polyhedron_3");
  QMP_EXPECT(p.quad_only, name);
  QMP_EXPECT_EQ(f_sm, f_ph, name << ": same sharp edges on both mesh types");
#endif
  std::cout << name << " split: " << s.faces << " quads, " << s.valence.percent_ideal << "% ideal, SJ min "
            << s.scaled_jacobian.min << " median " << s.scaled_jacobian.median << ", " << s.polychords.count
            << " polychords (" << s.polychords.self_intersecting << " self-intersecting), " << f_sm
            << " sharp edges" << std::endl;
}

int main()
{
  const std::string dir = data_dir();
  if(dir.empty()) { std::cerr << "QMP_CGAL_DATA_DIR is not set" << std::endl; return EXIT_FAILURE; }
  test_cube_quad(dir);
  test_split_data(dir, "fandisk.off");
  test_split_data(dir, "elephant.off");
  return qmp_test::report("test_core_data");
}
