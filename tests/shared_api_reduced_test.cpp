// The shared-API suite (shared_api_suite.hpp) on reduced affine forms: one
// symbol with Chebyshev approximations, three with min-range ones.
#include "shared_api_suite.hpp"

namespace {
using group_types =
    std::tuple<rc::reduced_affine<double>,
               rc::reduced_affine<double, 3, rc::rounding::outward, rc::approx::min_range>>;
} // namespace

RANGECAST_SHARED_API_SUITE("reduced affine 1, 3 min-range", group_types)
