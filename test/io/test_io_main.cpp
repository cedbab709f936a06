// Copyright (c) 2026 CGAL_Lens4D developers.
// SPDX-License-Identifier: LGPL-3.0-or-later
#define BOOST_TEST_MODULE CGAL_Lens4D_io
#include <boost/test/unit_test.hpp>
