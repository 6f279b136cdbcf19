// The shared-API suite (shared_api_suite.hpp) on interval<double> and interval<float>.
#include "shared_api_suite.hpp"

namespace {
using group_types = std::tuple<rc::interval<double>, rc::interval<float>>;
} // namespace

RANGECAST_SHARED_API_SUITE("interval", group_types)
