// SPDX-License-Identifier: GPL-3.0-or-later
//
// The measurements on small hand-computed cases (closed forms, to 1e-12),
// on Surface_mesh and Polyhedron_3, plus the JSON report and the Hausdorff error.

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/hausdorff_error.h>
#include <CGAL/Quad_mesh_processing/internal/quad_triangulation.h>
#include <CGAL/Quad_mesh_processing/statistics.h>

#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Polygon_mesh_processing/transform.h>
#include <CGAL/Aff_transformation_3.h>

#include <sstream>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

template <class Mesh>
void make_quad(Mesh& m, const std::array<std::array<double, 3>, 4>& p)
{
  std::vector<Point_3> pts;
  for(const auto& q : p) pts.push_back(Point_3(q[0], q[1], q[2]));
  std::vector<std::vector<std::size_t>> f = { { 0, 1, 2, 3 } };
  CGAL::Polygon_mesh_processing::polygon_soup_to_polygon_mesh(pts, f, m);
}

template <class Mesh>
void test_trapezoid()
{
  const std::string what = std::string("trapezoid on ") + mesh_name<Mesh>();
  // p0=(0,0) p1=(2,0) p2=(1.5,1) p3=(0.5,1): n = +z; every corner has sj = 1/sqrt(1.25);
  // angles: atan(2) = 63.43.. at the base, 180 - atan(2) at the top.
  Mesh m;
  make_quad(m, { { { 0, 0, 0 }, { 2, 0, 0 }, { 1.5, 1, 0 }, { 0.5, 1, 0 } } });
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  const double sj = 1. / std::sqrt(1.25);
  QMP_EXPECT_NEAR(s.scaled_jacobian.min, sj, 1e-12, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.median, sj, 1e-12, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.mean, sj, 1e-12, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.inverted_fraction, 0., 0., what);
  const double base = std::atan(2.) * 180. / CGAL_PI;
  QMP_EXPECT_EQ(s.angles.count, std::size_t(4), what);
  QMP_EXPECT_NEAR(s.angles.mean, 90., 1e-12, what);
  QMP_EXPECT_NEAR(s.angles.stddev, 90. - base, 1e-12, what);
  QMP_EXPECT_EQ(s.valence.interior_vertices, std::size_t(0), what);
  QMP_EXPECT_NEAR(s.valence.percent_ideal, 100., 0., what << ": no interior vertex counts as 100%");
  QMP_EXPECT_EQ(s.valence.boundary_vertices, std::size_t(4), what);
  QMP_EXPECT_EQ(s.valence.boundary_extraordinary, std::size_t(4), what);
  QMP_EXPECT_EQ(s.valence.boundary_worst, std::size_t(2), what);
  QMP_EXPECT_EQ(s.polychords.count, std::size_t(2), what);
  QMP_EXPECT_EQ(s.polychords.open, std::size_t(2), what);
  QMP_EXPECT_EQ(s.boundary_loops, std::size_t(1), what);
  QMP_EXPECT_EQ(s.euler_characteristic, 1L, what);
}

template <class Mesh>
void test_dart()
{
  const std::string what = std::string("dart on ") + mesh_name<Mesh>();
  // p0=(0,0) p1=(1,0) p2=(.25,.25) p3=(0,1): reflex corner at p2.
  // sj: corner 0 -> 1, corners 1 and 3 -> 0.25/sqrt(0.625) = 1/sqrt(10), corner 2 -> -0.5/0.625 = -0.8
  Mesh m;
  make_quad(m, { { { 0, 0, 0 }, { 1, 0, 0 }, { 0.25, 0.25, 0 }, { 0, 1, 0 } } });
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  QMP_EXPECT_NEAR(s.scaled_jacobian.min, -0.8, 1e-12, what);
  QMP_EXPECT_NEAR(s.scaled_jacobian.inverted_fraction, 1., 0., what);
  std::array<Point_3, 4> q = { Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0.25, 0.25, 0), Point_3(0, 1, 0) };
  QMP_EXPECT_NEAR(QMP::scaled_jacobian(q), -0.8, 1e-12, what);
  // rotating the corner order does not change the value
  std::array<Point_3, 4> r = { q[1], q[2], q[3], q[0] };
  QMP_EXPECT_NEAR(QMP::scaled_jacobian(r), -0.8, 1e-12, what);
  // angles: 90, acos(0.75/sqrt(0.625)) twice, acos(-0.6)
  const double a1 = std::acos(0.75 / std::sqrt(0.625)) * 180. / CGAL_PI, a2 = std::acos(-0.6) * 180. / CGAL_PI;
  const double mean = (90. + 2. * a1 + a2) / 4.;
  const double var = ((90. - mean) * (90. - mean) + 2. * (a1 - mean) * (a1 - mean) + (a2 - mean) * (a2 - mean)) / 4.;
  QMP_EXPECT_NEAR(s.angles.mean, mean, 1e-12, what);
  QMP_EXPECT_NEAR(s.angles.stddev, std::sqrt(var), 1e-12, what);
}

void test_degenerate_quads()
{
  // three collinear corners -> 0; a zero-length edge -> 0; a zero normal -> 0
  QMP_EXPECT_NEAR(QMP::scaled_jacobian(std::array<Point_3, 4>{ Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(2, 0, 0), Point_3(1, 1, 0) }), 0., 1e-15, "collinear");
  QMP_EXPECT_NEAR(QMP::scaled_jacobian(std::array<Point_3, 4>{ Point_3(0, 0, 0), Point_3(0, 0, 0), Point_3(1, 1, 0), Point_3(0, 1, 0) }), 0., 0., "zero edge");
  QMP_EXPECT_NEAR(QMP::scaled_jacobian(std::array<Point_3, 4>{ Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(0, 0, 0), Point_3(1, 0, 0) }), 0., 0., "zero normal");
  // a rectangle is 1 whatever its aspect ratio, a rhombus of angle 60 degrees gives sin(60)
  QMP_EXPECT_NEAR(QMP::scaled_jacobian(std::array<Point_3, 4>{ Point_3(0, 0, 0), Point_3(5, 0, 0), Point_3(5, 0.1, 0), Point_3(0, 0.1, 0) }), 1., 1e-12, "rectangle");
  const double c = 0.5, sn = std::sqrt(3.) / 2.;
  QMP_EXPECT_NEAR(QMP::scaled_jacobian(std::array<Point_3, 4>{ Point_3(0, 0, 0), Point_3(1, 0, 0), Point_3(1 + c, sn, 0), Point_3(c, sn, 0) }), sn, 1e-12, "rhombus");
}

template <class Mesh>
void test_valences()
{
  const std::string what = std::string("valences on ") + mesh_name<Mesh>();
  // 3x3 grid: 4 interior vertices of valence 4; boundary: 4 corners of valence 2, 8 of valence 3
  Mesh g;
  QMP::make_quad_grid(3, 3, g);
  QMP::Quad_mesh_statistics s = QMP::compute_statistics(g);
  QMP_EXPECT_EQ(s.valence.interior_vertices, std::size_t(4), what);
  QMP_EXPECT_EQ(s.valence.extraordinary, std::size_t(0), what);
  QMP_EXPECT_EQ(s.valence.boundary_vertices, std::size_t(12), what);
  QMP_EXPECT_EQ(s.valence.boundary_extraordinary, std::size_t(4), what);
  QMP_EXPECT_EQ(s.valence.boundary_worst, std::size_t(2), what);
  // median of the SJ: the lower median, with 9 squares all 1
  QMP_EXPECT_NEAR(s.scaled_jacobian.median, 1., 1e-15, what);
  // twice split icosahedron: 12 x 5, 20 x 3 (face points of the first split), the rest 4
  Mesh m;
  QMP::make_split_icosahedron(2, m);
  s = QMP::compute_statistics(m);
  QMP_EXPECT_EQ(s.vertices, std::size_t(242), what);
  QMP_EXPECT_EQ(s.valence.extraordinary, std::size_t(32), what);
  QMP_EXPECT_NEAR(s.valence.percent_ideal, 100. * 210. / 242., 1e-12, what);
  QMP_EXPECT_EQ(s.valence.worst, std::size_t(5), what);
}

template <class Mesh>
void test_json()
{
  Mesh m;
  QMP::make_quad_open_cylinder(8, 3, m);
  const QMP::Quad_mesh_statistics s = QMP::compute_statistics(m);
  std::ostringstream os;
  QMP::write_json(os, s);
  const Flat_json j(os.str());
  QMP_EXPECT(j.ok(), "JSON parses: " << os.str());
  QMP_EXPECT_EQ(j.str("vertices"), std::string("32"), "json vertices");
  QMP_EXPECT_EQ(j.str("quad_only"), std::string("true"), "json");
  QMP_EXPECT_EQ(j.str("boundary_loops"), std::string("2"), "json");
  QMP_EXPECT_EQ(j.str("euler_characteristic"), std::string("0"), "json");
  QMP_EXPECT_NEAR(j.num("valence.percent_ideal"), 100., 0., "json");
  QMP_EXPECT_NEAR(j.num("scaled_jacobian.min"), s.scaled_jacobian.min, 0., "json round-trips doubles");
  QMP_EXPECT_NEAR(j.num("angles.stddev"), s.angles.stddev, 0., "json round-trips doubles");
  QMP_EXPECT_EQ(j.str("polychords.count"), std::string("11"), "json: 8 open + 3 closed");
  QMP_EXPECT_EQ(j.str("polychords.open"), std::string("8"), "json");
  for(const char* k : { "valence.extraordinary", "valence.worst", "valence.boundary_extraordinary", "valence.boundary_worst",
                        "scaled_jacobian.median", "scaled_jacobian.mean", "scaled_jacobian.inverted_fraction", "angles.mean",
                        "polychords.closed", "polychords.self_intersecting", "faces", "manifold" })
    QMP_EXPECT(j.has(k), "json key " << k);
}

template <class Mesh>
void test_hausdorff()
{
  const std::string what = std::string("hausdorff on ") + mesh_name<Mesh>();
  Mesh a, b;
  QMP::make_quad_cube(4, a);
  QMP::make_quad_cube(4, b);
  QMP::Hausdorff_error h = QMP::hausdorff_error(a, b, 2000);
  QMP_EXPECT_NEAR(h.symmetric, 0., 1e-12, what << ": identical meshes");
  QMP_EXPECT_NEAR(h.bbox_diagonal, std::sqrt(3.), 1e-12, what);
  // translate b by 0.01 along z: the distance is exactly 0.01 (top and bottom faces move apart)
  CGAL::Polygon_mesh_processing::transform(CGAL::Aff_transformation_3<Kernel>(CGAL::TRANSLATION, Kernel::Vector_3(0, 0, 0.01)), b);
  h = QMP::hausdorff_error(a, b, 2000);
  QMP_EXPECT_NEAR(h.symmetric, 0.01, 1e-9, what << ": translated by 0.01");
  QMP_EXPECT_NEAR(h.relative, 0.01 / std::sqrt(3.), 1e-9, what);
  // deterministic for a fixed seed
  const QMP::Hausdorff_error h2 = QMP::hausdorff_error(a, b, 2000);
  QMP_EXPECT_EQ(h.a_to_b, h2.a_to_b, what << ": deterministic");
  bool thrown = false;
  Mesh empty;
  try { QMP::hausdorff_error(a, empty); } catch(const QMP::Bad_input_error&) { thrown = true; }
  QMP_EXPECT(thrown, what << ": empty mesh throws");
}

// A square with one corner lifted: CGAL's rule for the diagonal of a quad ties there (both
// dot products are 1), and the package's triangulation must not depend on where the face starts.
// The four rotations of the face split along the same diagonal, and measure 0 from each other.
template <class Mesh>
void test_tied_quad_triangulation()
{
  const std::string what = std::string("tied quad on ") + mesh_name<Mesh>();
  const std::array<std::array<double, 3>, 4> corners = { { { { 0., 0., 0. } }, { { 1., 0., 0. } }, { { 1., 1., 1. } }, { { 0., 1., 0. } } } };
  std::vector<Mesh> rotated(4);
  for(std::size_t r = 0; r < 4; ++r)
  {
    std::array<std::array<double, 3>, 4> p;
    for(std::size_t i = 0; i < 4; ++i) p[i] = corners[(i + r) % 4];
    make_quad(rotated[r], p);
    std::array<Point_3, 4> q;
    for(std::size_t i = 0; i < 4; ++i) q[i] = Point_3(p[i][0], p[i][1], p[i][2]);
    // the diagonal through the lifted corner (1, 1, 1) and the origin, the smallest corner
    const bool d02 = QMP::internal::split_along_02(q);
    const std::size_t a = d02 ? 0 : 1;
    const Point_3 u = q[a], v = q[a + 2];
    const bool through_origin = u == Point_3(0, 0, 0) || v == Point_3(0, 0, 0);
    QMP_EXPECT(through_origin, what << ": rotation " << r << " splits along " << u << " - " << v);
    // the triangulated copy has that diagonal as an edge
    Mesh t = rotated[r];
    QMP_EXPECT(QMP::internal::triangulate_quads_consistently(t), what);
    QMP_EXPECT_EQ(std::size_t(num_faces(t)), std::size_t(2), what << ": two triangles");
    bool has_edge = false;
    for(auto e : edges(t))
    {
      const Point_3 s = get(CGAL::vertex_point, t, source(e, t)), d = get(CGAL::vertex_point, t, target(e, t));
      if((s == Point_3(0, 0, 0) && d == Point_3(1, 1, 1)) || (d == Point_3(0, 0, 0) && s == Point_3(1, 1, 1))) has_edge = true;
    }
    QMP_EXPECT(has_edge, what << ": rotation " << r << ", the diagonal is not an edge of the triangulation");
  }
  for(std::size_t r = 1; r < 4; ++r)
    QMP_EXPECT_NEAR(QMP::hausdorff_error(rotated[0], rotated[r], 2000).symmetric, 0., 1e-12, what << ": rotation " << r);
}

int main()
{
  test_trapezoid<SM>(); QMP_ALSO_ON_POLYHEDRON(test_trapezoid<Polyhedron>());
  test_dart<SM>();      QMP_ALSO_ON_POLYHEDRON(test_dart<Polyhedron>());
  test_degenerate_quads();
  test_valences<SM>();  QMP_ALSO_ON_POLYHEDRON(test_valences<Polyhedron>());
  test_json<SM>();      QMP_ALSO_ON_POLYHEDRON(test_json<Polyhedron>());
  test_hausdorff<SM>(); QMP_ALSO_ON_POLYHEDRON(test_hausdorff<Polyhedron>());
  test_tied_quad_triangulation<SM>(); QMP_ALSO_ON_POLYHEDRON(test_tied_quad_triangulation<Polyhedron>());
  return qmp_test::report("test_core_statistics");
}
