// Shared by the test executables: checks that a call throws CGAL::Lens4D::Error with a code.
#ifndef CGAL_LENS4D_TEST_CHECK_ERROR_H
#define CGAL_LENS4D_TEST_CHECK_ERROR_H

#include <CGAL_Lens4D/Error.h>

#include <boost/test/unit_test.hpp>

#include <string>

namespace lens4d_test {

/// Checks that calling `f` throws CGAL::Lens4D::Error with code `code` and a real message.
template <typename F>
void check_error(F&& f, CGAL::Lens4D::Error_code code) {
  namespace L4 = CGAL::Lens4D;
  try {
    f();
    BOOST_ERROR("expected an Error " << L4::error_code_name(code) << ", nothing was thrown");
  } catch (const L4::Error& e) {
    BOOST_CHECK_MESSAGE(e.code() == code, "expected " << L4::error_code_name(code) << ", got "
                                                      << L4::error_code_name(e.code()) << ": "
                                                      << e.what());
    BOOST_CHECK(std::string(e.what()).size() > 10);
  }
}

} // namespace lens4d_test

#endif
