#define BOOST_TEST_MODULE CGAL_Lens4D_core
#include <boost/test/unit_test.hpp>
