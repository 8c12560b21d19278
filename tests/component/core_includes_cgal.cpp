// A program on the core alone (arges::arges, no CGAL) that includes a header of the cgal
// component: it must stop at compile time with cgal/component.hpp's #error, naming the
// component, not compile CGAL's code and fail to link. Built by the test component.core_only
// (tests/CMakeLists.txt), which expects that message.
#include <arges/cgal/attributes/crsp.hpp>

int main() { return arges::attributes::crsp{}.parameters().empty() ? 1 : 0; }
