// The shared-API suite (shared_api_suite.hpp) on interval<double> and
// interval<float>, and dual numbers over reduced affine forms.
#include "shared_api_suite.hpp"

namespace {
using group_types =
    std::tuple<rc::interval<double>, rc::interval<float>, rc::dual<rc::reduced_affine<double>>>;
} // namespace

RANGECAST_SHARED_API_SUITE("interval, dual reduced", group_types)
