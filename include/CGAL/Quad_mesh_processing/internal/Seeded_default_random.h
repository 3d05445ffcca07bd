// SPDX-License-Identifier: GPL-3.0-or-later
//
// Copyright (c) 2026 The Quad_mesh_processing authors.

#ifndef CGAL_QUAD_MESH_PROCESSING_INTERNAL_SEEDED_DEFAULT_RANDOM_H
#define CGAL_QUAD_MESH_PROCESSING_INTERNAL_SEEDED_DEFAULT_RANDOM_H

#include <CGAL/Random.h>

namespace CGAL {
namespace Quad_mesh_processing {
namespace internal {

// CGAL 5.5's random point generators on triangle meshes (used by
// PMP::sample_triangle_mesh() and PMP::approximate_Hausdorff_distance()) pick the
// faces from the CGAL::Random given with random_seed(), but the points inside a face
// from CGAL::get_default_random(), which is seeded from the time: two runs with the
// same seed sample different points. This seeds the (thread-local) default generator
// for the lifetime of the object and restores it afterwards.
class Seeded_default_random
{
public:
  explicit Seeded_default_random(unsigned int seed) : saved_(CGAL::get_default_random())
  {
    CGAL::get_default_random() = CGAL::Random(seed);
  }
  ~Seeded_default_random() { CGAL::get_default_random() = saved_; }
  Seeded_default_random(const Seeded_default_random&) = delete;
  Seeded_default_random& operator=(const Seeded_default_random&) = delete;

private:
  CGAL::Random saved_;
};

} // namespace internal
} // namespace Quad_mesh_processing
} // namespace CGAL

#endif // CGAL_QUAD_MESH_PROCESSING_INTERNAL_SEEDED_DEFAULT_RANDOM_H
