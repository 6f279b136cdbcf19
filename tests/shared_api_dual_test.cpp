// The shared-API suite (shared_api_suite.hpp) on dual numbers over interval and affine.
#include "shared_api_suite.hpp"

namespace {
using group_types = std::tuple<rc::dual<rc::interval<double>>, rc::dual<rc::affine<double, 8>>>;
} // namespace

RANGECAST_SHARED_API_SUITE("dual", group_types)
