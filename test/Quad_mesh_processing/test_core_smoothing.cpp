// SPDX-License-Identifier: GPL-3.0-or-later
//
// smooth_quad_mesh(): quality improves, vertices stay on the reference surface
// and curves, corners and constrained vertices stay, no quad is ever inverted.
// improve_quad_shapes(): a quad with a corner close to 180 degrees is repaired by
// moving single vertices; constrained and border vertices stay. With the mean objective
// the median rises, the worst quad keeps its floor and the vertices stay on the reference.

#include "test_mesh_types.h"

#include <CGAL/Quad_mesh_processing/Reference_surface.h>
#include <CGAL/Quad_mesh_processing/generators.h>
#include <CGAL/Quad_mesh_processing/improve_quad_shapes.h>
#include <CGAL/Quad_mesh_processing/mesh_validity.h>
#include <CGAL/Quad_mesh_processing/smooth_quad_mesh.h>
#include <CGAL/Quad_mesh_processing/statistics.h>
#include <CGAL/Quad_mesh_processing/internal/erosion_guard.h>

#include <CGAL/Random.h>

#include <cmath>
#include <unordered_map>

namespace QMP = CGAL::Quad_mesh_processing;
using namespace qmp_test;

template <class Mesh>
bool all_quads_positive(const Mesh& m)
{
  const auto s = QMP::compute_statistics(m);
  return s.scaled_jacobian.count == count_faces(m) && s.scaled_jacobian.min > 0.;
}

template <class Mesh>
void test_plane()
{
  const std::string what = std::string("jittered grid, ") + mesh_name<Mesh>();
  Mesh m;
  QMP::make_quad_grid(12, 12, m, 12., 12.);
  auto vpm = get(CGAL::vertex_point, m);
  CGAL::Random rng(1);
  for(auto v : vertices(m))
  {
    const Point_3 p = get(vpm, v);
    const bool bx = p.x() == 0. || p.x() == 12., by = p.y() == 0. || p.y() == 12.;
    const double dx = bx ? 0. : rng.get_double(-0.3, 0.3), dy = by ? 0. : rng.get_double(-0.3, 0.3);
    put(vpm, v, Point_3(p.x() + dx, p.y() + dy, 0.));
  }
  QMP_EXPECT(all_quads_positive(m), what << ": the jittered grid is valid");
  const double before = QMP::compute_statistics(m).scaled_jacobian.min;
  const std::size_t moves = QMP::smooth_quad_mesh(m, static_cast<const QMP::Reference_surface<Kernel>*>(nullptr),
                                                  CGAL::parameters::number_of_iterations(20));
  const auto s = QMP::compute_statistics(m);
  QMP_EXPECT(moves > 0, what);
  QMP_EXPECT(s.scaled_jacobian.min > before && s.scaled_jacobian.min > 0.95,
             what << ": SJ min " << before << " -> " << s.scaled_jacobian.min);
  for(auto v : vertices(m))
  {
    const Point_3 p = get(vpm, v);
    QMP_EXPECT(p.z() == 0., what << ": stays in the plane");
    QMP_EXPECT(p.x() >= 0. && p.x() <= 12. && p.y() >= 0. && p.y() <= 12., what << ": stays in the square");
  }
  // the 4 corners do not move
  std::size_t corners = 0;
  for(auto v : vertices(m))
  {
    const Point_3 p = get(vpm, v);
    if((p.x() == 0. || p.x() == 12.) && (p.y() == 0. || p.y() == 12.)) ++corners;
  }
  QMP_EXPECT_EQ(corners, std::size_t(4), what);
}

template <class Mesh>
void test_cube_features()
{
  const std::string what = std::string("cube with features, ") + mesh_name<Mesh>();
  Mesh ref;
  QMP::make_quad_cube(1, ref, 2.);
  std::unordered_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool> fref;
  for(auto e : edges(ref)) fref[e] = true; // all 12 cube edges are sharp
  const QMP::Reference_surface<Kernel> reference(ref, CGAL::parameters::edge_is_constrained_map(boost::make_assoc_property_map(fref)));
  QMP_EXPECT_EQ(reference.feature_segments().size(), std::size_t(12), what);

  Mesh m;
  QMP::make_quad_cube(6, m, 2.);
  auto vpm = get(CGAL::vertex_point, m);
  std::unordered_map<typename boost::graph_traits<Mesh>::edge_descriptor, bool> fm;
  auto on_cube_edge = [](const Point_3& p) {
    int extreme = 0;
    for(int k = 0; k < 3; ++k) extreme += (std::fabs(p[k]) < 1e-12 || std::fabs(p[k] - 2.) < 1e-12) ? 1 : 0;
    return extreme >= 2;
  };
  for(auto e : edges(m)) fm[e] = on_cube_edge(get(vpm, source(e, m))) && on_cube_edge(get(vpm, target(e, m)));
  // jitter: along the cube edge for curve vertices, in the face plane for the others
  CGAL::Random rng(2);
  std::vector<std::pair<typename boost::graph_traits<Mesh>::vertex_descriptor, Point_3>> corners;
  for(auto v : vertices(m))
  {
    Point_3 p = get(vpm, v);
    double c[3] = { p.x(), p.y(), p.z() };
    int extreme = 0;
    for(int k = 0; k < 3; ++k) extreme += (c[k] == 0. || c[k] == 2.) ? 1 : 0;
    if(extreme == 3) { corners.emplace_back(v, p); continue; }
    for(int k = 0; k < 3; ++k) if(c[k] != 0. && c[k] != 2.) c[k] += rng.get_double(-0.08, 0.08);
    put(vpm, v, Point_3(c[0], c[1], c[2]));
  }
  QMP_EXPECT(all_quads_positive(m), what << ": jittered cube valid");
  const double before = QMP::compute_statistics(m).scaled_jacobian.min;
  QMP::smooth_quad_mesh(m, &reference, CGAL::parameters::number_of_iterations(10).edge_is_constrained_map(boost::make_assoc_property_map(fm)));
  const auto s = QMP::compute_statistics(m);
  QMP_EXPECT(s.scaled_jacobian.min > before, what << ": SJ min " << before << " -> " << s.scaled_jacobian.min);
  QMP_EXPECT(s.scaled_jacobian.min > 0.9, what << ": SJ min " << s.scaled_jacobian.min);
  for(const auto& c : corners) QMP_EXPECT(get(vpm, c.first) == c.second, what << ": corners do not move");
  double worst_surface = 0., worst_curve = 0.;
  for(auto v : vertices(m))
  {
    const Point_3 p = get(vpm, v);
    worst_surface = std::max(worst_surface, reference.squared_distance(p));
    bool curve = false;
    for(auto h : CGAL::halfedges_around_target(v, m)) curve = curve || fm[edge(h, m)];
    if(curve) worst_curve = std::max(worst_curve, CGAL::to_double(CGAL::squared_distance(p, reference.project_to_features(p))));
  }
  QMP_EXPECT(worst_surface < 1e-20, what << ": on the reference surface, d^2 = " << worst_surface);
  QMP_EXPECT(worst_curve < 1e-20, what << ": feature vertices on the feature curves, d^2 = " << worst_curve);
}

// 3840 quads with their vertices on the unit sphere (the reference of the sphere tests)
template <class Mesh>
void make_unit_sphere(Mesh& ref)
{
  QMP::make_split_icosahedron(4, ref, 1.);
  auto rp = get(CGAL::vertex_point, ref);
  for(auto v : vertices(ref)) { const auto d = get(rp, v) - CGAL::ORIGIN; put(rp, v, CGAL::ORIGIN + d / std::sqrt(d.squared_length())); }
}

// Reference_surface::is_within() agrees with squared_distance() (random points and radii,
// fixed seed; only answers within rounding of the radius may differ), is true at distance 0
// on a vertex of the input and false far away.
template <class Mesh>
void test_is_within()
{
  const std::string what = std::string("Reference_surface::is_within, ") + mesh_name<Mesh>();
  Mesh sphere;
  make_unit_sphere(sphere);
  const QMP::Reference_surface<Kernel> reference(sphere);
  CGAL::Random rng(7);
  std::size_t disagree = 0, inside = 0, n = 20000;
  for(std::size_t i = 0; i < n; ++i)
  {
    const Point_3 p(rng.get_double(-1.5, 1.5), rng.get_double(-1.5, 1.5), rng.get_double(-1.5, 1.5));
    const double r = rng.get_double(0., 0.5);
    const double d = std::sqrt(reference.squared_distance(p));
    const bool w = reference.is_within(p, r);
    if(std::abs(d - r) > 1e-12 && w != (d <= r)) ++disagree;
    if(w) ++inside;
  }
  QMP_EXPECT_EQ(disagree, std::size_t(0), what << ": against squared_distance()");
  QMP_EXPECT(inside > n / 10 && inside < n - n / 10, what << ": " << inside << " of " << n << " within: both answers must occur");
  const Point_3 v = get(CGAL::vertex_point, sphere, *vertices(sphere).begin());
  QMP_EXPECT(reference.is_within(v, 0.), what << ": a vertex of the input is within 0");
  QMP_EXPECT(!reference.is_within(Point_3(3., 0., 0.), 1.9), what << ": (3, 0, 0) is 2 from the unit sphere");
  QMP_EXPECT(reference.is_within(Point_3(3., 0., 0.), 2.01), what << ": (3, 0, 0) is 2 from the unit sphere");
  QMP_EXPECT(!reference.is_within(v, -1.) && !reference.is_within(v, std::nan("")), what << ": a negative or NaN radius");
}

// a cube of n x n quads per side, centred at the origin, with its vertices moved onto the unit
// sphere: radially (onto null) or by projection onto the reference `onto`
template <class Mesh>
void make_cube_on_sphere(int n, Mesh& m, const QMP::Reference_surface<Kernel>* onto)
{
  QMP::make_quad_cube(n, m, 2.);
  auto vpm = get(CGAL::vertex_point, m);
  for(auto v : vertices(m))
  {
    const auto d = get(vpm, v) - Point_3(1, 1, 1);
    put(vpm, v, onto ? onto->project(CGAL::ORIGIN + d) : CGAL::ORIGIN + d / std::sqrt(d.squared_length()));
  }
}

template <class Mesh>
void test_sphere_never_inverts()
{
  const std::string what = std::string("sphere, ") + mesh_name<Mesh>();
  Mesh ref;
  make_unit_sphere(ref);
  const QMP::Reference_surface<Kernel> reference(ref);
  Mesh m;
  make_cube_on_sphere(5, m, nullptr);
  auto vpm = get(CGAL::vertex_point, m);
  const double before = QMP::compute_statistics(m).scaled_jacobian.min;
  // heavy weights on one face make the centroidal targets lopsided; still never an inversion
  std::unordered_map<typename boost::graph_traits<Mesh>::face_descriptor, double> w;
  std::size_t i = 0;
  for(auto f : faces(m)) w[f] = (i++ % 7 == 0) ? 3. : 1.;
  for(int round = 0; round < 5; ++round)
  {
    QMP::smooth_quad_mesh(m, &reference, QMP::parameters::face_weight_map(boost::make_assoc_property_map(w)).number_of_iterations(2));
    QMP_EXPECT(all_quads_positive(m), what << ": no inverted quad after round " << round);
    QMP_EXPECT(QMP::check_mesh_validity(m).is_valid_quad_mesh(), what);
  }
  double worst = 0.;
  for(auto v : vertices(m)) worst = std::max(worst, reference.squared_distance(get(vpm, v)));
  QMP_EXPECT(worst < 1e-20, what << ": on the reference, d^2 = " << worst);
  std::cout << what << ": SJ min " << before << " -> " << QMP::compute_statistics(m).scaled_jacobian.min << std::endl;
}

// An interior vertex of a planar 8x8 grid moved from (3, 3) to (3.45, 3.45): the quad
// [3, 4]^2 gets a corner of scaled Jacobian 0.198 there.
template <class Mesh>
void make_dart_grid(Mesh& m, typename boost::graph_traits<Mesh>::vertex_descriptor& moved)
{
  QMP::make_quad_grid(8, 8, m, 8., 8.);
  auto vpm = get(CGAL::vertex_point, m);
  for(auto v : vertices(m))
    if(get(vpm, v) == Point_3(3., 3., 0.)) { moved = v; put(vpm, v, Point_3(3.45, 3.45, 0.)); }
}

template <class Mesh>
void test_worst_quads()
{
  const std::string what = std::string("improve_quad_shapes, ") + mesh_name<Mesh>();
  typedef typename boost::graph_traits<Mesh>::vertex_descriptor vertex_descriptor;
  {
    Mesh m;
    vertex_descriptor moved;
    make_dart_grid(m, moved);
    auto vpm = get(CGAL::vertex_point, m);
    const auto before = QMP::compute_statistics(m);
    QMP_EXPECT_NEAR(before.scaled_jacobian.min, 0.1 / 0.505, 1e-12, what << ": the constructed dart");
    std::vector<Point_3> border;
    for(auto v : vertices(m)) if(QMP::internal::is_boundary_vertex(v, m)) border.push_back(get(vpm, v));
    const std::size_t moves = QMP::improve_quad_shapes(m, static_cast<const QMP::Reference_surface<Kernel>*>(nullptr));
    const auto after = QMP::compute_statistics(m);
    QMP_EXPECT(moves > 0, what << ": moves");
    QMP_EXPECT(after.scaled_jacobian.min > 0.9, what << ": SJ min " << before.scaled_jacobian.min << " -> " << after.scaled_jacobian.min);
    QMP_EXPECT(QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": valid");
    QMP_EXPECT_EQ(count_faces(m), 64u, what);
    QMP_EXPECT_EQ(count_vertices(m), 81u, what);
    std::size_t k = 0;
    for(auto v : vertices(m))
    {
      QMP_EXPECT(get(vpm, v).z() == 0., what << ": stays in the plane");
      if(QMP::internal::is_boundary_vertex(v, m)) QMP_EXPECT(get(vpm, v) == border[k++], what << ": a border vertex moved");
    }
    std::cout << what << ": SJ min " << before.scaled_jacobian.min << " -> " << after.scaled_jacobian.min << " in " << moves
              << " moves" << std::endl;
  }
  {
    // the dart vertex constrained: it stays, its neighbours move, and no quad gets worse
    Mesh m;
    vertex_descriptor moved;
    make_dart_grid(m, moved);
    auto vpm = get(CGAL::vertex_point, m);
    std::map<vertex_descriptor, bool> fixed;
    for(auto v : vertices(m)) fixed[v] = (v == moved);
    const double before = QMP::compute_statistics(m).scaled_jacobian.min;
    QMP::improve_quad_shapes(m, static_cast<const QMP::Reference_surface<Kernel>*>(nullptr),
                             CGAL::parameters::vertex_is_constrained_map(boost::make_assoc_property_map(fixed)));
    QMP_EXPECT(get(vpm, moved) == Point_3(3.45, 3.45, 0.), what << ": the constrained vertex stays");
    const double after = QMP::compute_statistics(m).scaled_jacobian.min;
    QMP_EXPECT(after > before, what << ": constrained dart, SJ min " << before << " -> " << after);
  }
  {
    // threshold 0: nothing is below it, the mesh is unchanged
    Mesh m;
    vertex_descriptor moved;
    make_dart_grid(m, moved);
    const Soup s0 = to_soup(m);
    const std::size_t moves = QMP::improve_quad_shapes(m, static_cast<const QMP::Reference_surface<Kernel>*>(nullptr),
                                                       QMP::parameters::quality_threshold(0.));
    QMP_EXPECT_EQ(moves, 0u, what << ": threshold 0");
    const Soup s1 = to_soup(m);
    QMP_EXPECT(s0.points == s1.points && s0.faces == s1.faces, what << ": threshold 0 leaves the mesh unchanged");
  }
}

// Shape_objective::mean_quad: on a planar grid with jittered interior vertices the median and
// the mean scaled Jacobian rise, the worst quad stays at least min(0.5, its value before), the
// border stays; on a cube projected onto the sphere the vertices stay on the reference and no
// quad inverts; a threshold of 0 moves nothing.
template <class Mesh>
void test_mean_quads()
{
  const std::string what = std::string("improve_quad_shapes mean_quad, ") + mesh_name<Mesh>();
  auto mean_sj = [](const Mesh& m) {
    double s = 0.;
    std::size_t n = 0;
    auto vpm = get(CGAL::vertex_point, m);
    for(auto f : faces(m)) { s += QMP::scaled_jacobian(QMP::internal::Operators::quad_points(f, m, vpm)); ++n; }
    return s / double(n);
  };
  {
    Mesh m;
    QMP::make_quad_grid(12, 12, m, 12., 12.);
    auto vpm = get(CGAL::vertex_point, m);
    CGAL::Random rng(7);
    for(auto v : vertices(m))
      if(!QMP::internal::is_boundary_vertex(v, m))
      {
        const Point_3 p = get(vpm, v);
        put(vpm, v, Point_3(p.x() + rng.get_double(-0.3, 0.3), p.y() + rng.get_double(-0.3, 0.3), 0.));
      }
    std::vector<Point_3> border;
    for(auto v : vertices(m)) if(QMP::internal::is_boundary_vertex(v, m)) border.push_back(get(vpm, v));
    const auto before = QMP::compute_statistics(m).scaled_jacobian;
    const double mean_before = mean_sj(m);
    const std::size_t moves = QMP::improve_quad_shapes(m, static_cast<const QMP::Reference_surface<Kernel>*>(nullptr),
                                                       QMP::parameters::shape_objective(QMP::Shape_objective::mean_quad));
    const auto after = QMP::compute_statistics(m).scaled_jacobian;
    const double mean_after = mean_sj(m);
    std::cout << what << ": jittered grid, " << moves << " moves, SJ min " << before.min << " -> " << after.min << ", median "
              << before.median << " -> " << after.median << ", mean " << mean_before << " -> " << mean_after << std::endl;
    QMP_EXPECT(moves > 0, what << ": moves");
    QMP_EXPECT(after.median > before.median + 0.05 && after.median > 0.97, what << ": median " << before.median << " -> " << after.median);
    QMP_EXPECT(mean_after > mean_before, what << ": mean " << mean_before << " -> " << mean_after);
    QMP_EXPECT(after.min >= (std::min)(0.5, before.min), what << ": worst quad " << before.min << " -> " << after.min);
    QMP_EXPECT(QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": valid");
    std::size_t k = 0;
    for(auto v : vertices(m))
    {
      QMP_EXPECT(get(vpm, v).z() == 0., what << ": stays in the plane");
      if(QMP::internal::is_boundary_vertex(v, m)) QMP_EXPECT(get(vpm, v) == border[k++], what << ": a border vertex moved");
    }
    // a threshold of 0: no vertex has a mean below it
    const Soup s0 = to_soup(m);
    QMP_EXPECT_EQ(QMP::improve_quad_shapes(m, static_cast<const QMP::Reference_surface<Kernel>*>(nullptr),
                                           QMP::parameters::shape_objective(QMP::Shape_objective::mean_quad,
                                                                            QMP::parameters::quality_threshold(0.))),
                  0u, what << ": threshold 0");
    const Soup s1 = to_soup(m);
    QMP_EXPECT(s0.points == s1.points, what << ": threshold 0 leaves the mesh unchanged");
  }
  {
    Mesh ref;
    make_unit_sphere(ref);
    const QMP::Reference_surface<Kernel> reference(ref);
    Mesh m;
    make_cube_on_sphere(6, m, &reference);
    auto vpm = get(CGAL::vertex_point, m);
    const auto before = QMP::compute_statistics(m).scaled_jacobian;
    QMP::improve_quad_shapes(m, &reference, QMP::parameters::shape_objective(QMP::Shape_objective::mean_quad));
    const auto after = QMP::compute_statistics(m).scaled_jacobian;
    std::cout << what << ": projected cube, SJ min " << before.min << " -> " << after.min << ", median " << before.median << " -> "
              << after.median << std::endl;
    QMP_EXPECT(all_quads_positive(m) && QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": projected cube valid");
    QMP_EXPECT(after.median > before.median, what << ": projected cube median " << before.median << " -> " << after.median);
    QMP_EXPECT(after.min >= (std::min)(0.5, before.min), what << ": projected cube worst " << before.min << " -> " << after.min);
    double worst = 0.;
    for(auto v : vertices(m)) worst = std::max(worst, reference.squared_distance(get(vpm, v)));
    QMP_EXPECT(worst < 1e-20, what << ": on the reference, d^2 = " << worst);
  }
}

// The erosion test: a blade (a row of vertices of a grid lifted high) is its own reference.
// The relaxation pulls the ends of its top edge inwards along it (the centroid of their faces
// lies inside), every vertex staying on the reference, so the blade's corners are lost. With the
// test, every vertex of the reference stays within max_relative_erosion d_B of the quads.
template <class Mesh>
double farthest_reference_vertex(const Mesh& ref, const Mesh& m)
{
  std::vector<QMP::internal::Fan_quad<Kernel>> quads;
  auto vpm = get(CGAL::vertex_point, m);
  for(auto f : faces(m))
  {
    std::array<Point_3, 4> q;
    std::size_t i = 0;
    for(auto v : CGAL::vertices_around_face(halfedge(f, m), m)) q[i++] = get(vpm, v);
    quads.emplace_back(q);
  }
  double worst = 0.;
  for(auto v : vertices(ref))
  {
    const Point_3 y = get(CGAL::vertex_point, ref, v);
    worst = (std::max)(worst, std::sqrt(QMP::internal::squared_distance_to_quads<Kernel>(y, quads)));
  }
  return worst;
}

template <class Mesh>
void test_erosion()
{
  const std::string what = std::string("blade, ") + mesh_name<Mesh>();
  Mesh ref;
  QMP::make_quad_grid(12, 12, ref, 12., 12.);
  auto rpm = get(CGAL::vertex_point, ref);
  for(auto v : vertices(ref))
  {
    const Point_3 p = get(rpm, v);
    if(p.y() == 6. && p.x() >= 3. && p.x() <= 9.) put(rpm, v, Point_3(p.x(), p.y(), 4.));
  }
  const QMP::Reference_surface<Kernel> reference(ref);
  const double dB = reference.bbox_diagonal();
  QMP_EXPECT(std::fabs(dB - std::sqrt(12. * 12. * 2. + 16.)) < 1e-12, what << ": d_B " << dB);
  for(const double e : { 0., QMP::default_max_relative_erosion, 0.02 })
  {
    Mesh m = ref;
    QMP::smooth_quad_mesh(m, &reference, QMP::parameters::max_relative_erosion(e, CGAL::parameters::number_of_iterations(10)));
    QMP_EXPECT(all_quads_positive(m) && QMP::check_mesh_validity(m).is_valid_quad_mesh(), what << ": valid");
    const double worst = farthest_reference_vertex(ref, m) / dB;
    std::cout << what << ": max_relative_erosion " << e << ", farthest reference vertex " << worst << " d_B" << std::endl;
    if(e == 0.) QMP_EXPECT(worst > 0.02, what << ": without the test the blade's corners are lost (" << worst << " d_B)");
    else QMP_EXPECT(worst <= e * (1. + 1e-9), what << ": farthest reference vertex " << worst << " d_B, bound " << e);
  }
}

int main()
{
  test_erosion<SM>(); QMP_ALSO_ON_POLYHEDRON(test_erosion<Polyhedron>());
  test_worst_quads<SM>(); QMP_ALSO_ON_POLYHEDRON(test_worst_quads<Polyhedron>());
  test_mean_quads<SM>(); QMP_ALSO_ON_POLYHEDRON(test_mean_quads<Polyhedron>());
  test_plane<SM>(); QMP_ALSO_ON_POLYHEDRON(test_plane<Polyhedron>());
  test_is_within<SM>(); QMP_ALSO_ON_POLYHEDRON(test_is_within<Polyhedron>());
  test_cube_features<SM>(); QMP_ALSO_ON_POLYHEDRON(test_cube_features<Polyhedron>());
  test_sphere_never_inverts<SM>(); QMP_ALSO_ON_POLYHEDRON(test_sphere_never_inverts<Polyhedron>());
  return qmp_test::report("test_core_smoothing");
}
