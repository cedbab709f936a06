#define BOOST_TEST_MODULE CGAL_Lens4D_solid
#include <boost/test/unit_test.hpp>
