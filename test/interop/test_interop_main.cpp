#define BOOST_TEST_MODULE CGAL_Lens4D_interop
#include <boost/test/unit_test.hpp>
