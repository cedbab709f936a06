// Empty stand-in for CGAL's list of named parameters, read by doxygen only (doc/Doxyfile):
// CGAL's own parameters are documented by CGAL.
