#define BOOST_TEST_MODULE CGAL_Lens4D_measurements
#include <boost/test/unit_test.hpp>
