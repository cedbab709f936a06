#define BOOST_TEST_MODULE CGAL_Lens4D_segmentation
#include <boost/test/unit_test.hpp>
