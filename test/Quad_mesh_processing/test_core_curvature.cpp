// SPDX-License-Identifier: GPL-3.0-or-later
//
// Principal curvatures (Monge jet fitting on kd-tree neighbourhoods) and the
// default qCoarsen attributes on analytic surfaces: sphere and torus.

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/curvature_attributes.h>
#include <CGAL/Quad_mesh_processing/generators.h>

#include <unordered_map>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

template <class Mesh>
void test_sphere()
{
  const std::string what = std::string("sphere, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_cube(12, m, 2.);
  auto vpm = get(CGAL::vertex_point, m);
  const double R = 3.;
  for(auto v : vertices(m))
  {
    const Point_3 p = get(vpm, v);
    const Kernel::Vector_3 d = p - Point_3(1, 1, 1);
    put(vpm, v, CGAL::ORIGIN + d * (R / std::sqrt(d.squared_length())));
  }
  auto curv = get(CGAL::dynamic_vertex_property_t<QMP::Principal_curvatures>(), m);
  QMP::estimate_principal_curvatures(m, curv);
  std::size_t n = 0;
  double worst = 0.;
  for(auto v : vertices(m))
  {
    const QMP::Principal_curvatures pc = get(curv, v);
    QMP_EXPECT(pc.valid, what << ": fitting failed");
    worst = std::max({ worst, std::fabs(std::fabs(pc.k_max) - 1. / R), std::fabs(std::fabs(pc.k_min) - 1. / R) });
    // the normal is oriented outwards like the mesh
    const Point_3 p = get(vpm, v);
    QMP_EXPECT(pc.normal[0] * p.x() + pc.normal[1] * p.y() + pc.normal[2] * p.z() > 0., what << ": outward normal");
    ++n;
  }
  QMP_EXPECT(worst < 0.005 / R, what << ": |k| = 1/R within 0.5%, worst deviation " << worst);
  std::cout << what << ": " << n << " vertices, max | |k| - 1/R | = " << worst << std::endl;

  std::unordered_map<typename boost::graph_traits<Mesh>::face_descriptor, double> imp;
  std::unordered_map<typename boost::graph_traits<Mesh>::face_descriptor, std::array<double, 3>> al;
  QMP::compute_curvature_attributes(m, boost::make_assoc_property_map(imp), boost::make_assoc_property_map(al));
  for(const auto& x : imp) QMP_EXPECT(x.second >= 1. && x.second <= 3., what << ": importance in [1, 3]");
}

template <class Mesh>
void test_torus()
{
  const std::string what = std::string("torus, ") + mesh_name<Mesh>();
  const double R = 1., r = 0.4;
  Mesh m;
  QMP::make_quad_torus(96, 48, m, R, r);
  auto vpm = get(CGAL::vertex_point, m);
  auto curv = get(CGAL::dynamic_vertex_property_t<QMP::Principal_curvatures>(), m);
  QMP::estimate_principal_curvatures(m, curv, 24);
  double worst_tube = 0., worst_dir = 0., worst_other = 0.;
  for(auto v : vertices(m))
  {
    const QMP::Principal_curvatures pc = get(curv, v);
    const Point_3 p = get(vpm, v);
    const double rho = std::sqrt(p.x() * p.x() + p.y() * p.y());
    const double cos_t = (rho - R) / r;
    // exact principal curvatures: 1/r around the tube, cos(t)/(R + r cos(t)) along the axis circle
    const double k_tube = 1. / r, k_ring = cos_t / (R + r * cos_t);
    const double a = std::fabs(pc.k_max), b = std::fabs(pc.k_min);
    const double big = std::max(a, b), small = std::min(a, b);
    worst_tube = std::max(worst_tube, std::fabs(big - k_tube) / k_tube);
    worst_other = std::max(worst_other, std::fabs(small - std::fabs(k_ring)));
    // the direction of the tube curvature lies in the meridian plane: orthogonal to the ring tangent (-y, x, 0)
    const auto& d = (a >= b) ? pc.d_max : pc.d_min;
    worst_dir = std::max(worst_dir, std::fabs(-p.y() * d[0] + p.x() * d[1]) / rho);
  }
  QMP_EXPECT(worst_tube < 0.01, what << ": tube curvature 1/r within 1%, worst " << worst_tube);
  QMP_EXPECT(worst_other < 0.02, what << ": ring curvature within 0.02, worst " << worst_other);
  QMP_EXPECT(worst_dir < 0.01, what << ": tube direction in the meridian plane, worst |cos| " << worst_dir);
  std::cout << what << ": tube curvature rel. error " << worst_tube << ", ring abs. error " << worst_other
            << ", direction |cos| " << worst_dir << std::endl;

  // importance is higher on the inside of the torus (|k_ring| larger there, 1/0.6 vs 1/1.4)
  std::unordered_map<typename boost::graph_traits<Mesh>::face_descriptor, double> imp;
  std::unordered_map<typename boost::graph_traits<Mesh>::face_descriptor, std::array<double, 3>> al;
  QMP::compute_curvature_attributes(m, boost::make_assoc_property_map(imp), boost::make_assoc_property_map(al));
  double inner = 0., outer = 0.;
  std::size_t ni = 0, no = 0;
  for(auto f : faces(m))
  {
    const Point_3 c = get(vpm, target(halfedge(f, m), m));
    const double rho = std::sqrt(c.x() * c.x() + c.y() * c.y());
    if(rho < R - 0.3) { inner += imp[f]; ++ni; }
    if(rho > R + 0.3) { outer += imp[f]; ++no; }
    const auto& d = al[f];
    QMP_EXPECT(std::fabs(std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]) - 1.) < 1e-9, what << ": unit alignment vector");
  }
  QMP_EXPECT(ni > 0 && no > 0 && inner / double(ni) > outer / double(no), what << ": inside more important than outside");
}

void test_bad_input()
{
  SM m;
  QMP::make_quad_grid(1, 1, m);
  auto curv = get(CGAL::dynamic_vertex_property_t<QMP::Principal_curvatures>(), m);
  bool thrown = false;
  try { QMP::estimate_principal_curvatures(m, curv); } catch(const QMP::Bad_input_error&) { thrown = true; }
  QMP_EXPECT(thrown, "4 vertices cannot support 24 neighbours");
  // a flat grid: curvature zero, fitting valid
  QMP::make_quad_grid(10, 10, m);
  auto c2 = get(CGAL::dynamic_vertex_property_t<QMP::Principal_curvatures>(), m);
  for(std::size_t k : { 8, 24 })
  {
    QMP::estimate_principal_curvatures(m, c2, k);
    double worst = 0.;
    bool valid = true;
    for(auto v : vertices(m))
    {
      const QMP::Principal_curvatures pc = get(c2, v);
      valid = valid && pc.valid;
      worst = std::max({ worst, std::fabs(pc.k_max), std::fabs(pc.k_min) });
    }
    QMP_EXPECT(valid && worst < 1e-6, "flat grid, " << k << " neighbours: zero curvature, worst " << worst);
  }
}

int main()
{
  test_sphere<SM>(); QMP_ALSO_ON_POLYHEDRON(test_sphere<Polyhedron>());
  test_torus<SM>(); QMP_ALSO_ON_POLYHEDRON(test_torus<Polyhedron>());
  test_bad_input();
  return qmp_test::report("test_core_curvature");
}
