// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
//
// The main file of test_mesh_io: Medit .mesh, .vtu, JSON writer and atomic output files.

#define BOOST_TEST_MODULE CGAL_Lens4D_mesh_io
#include <boost/test/unit_test.hpp>
