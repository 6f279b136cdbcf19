// The shared-API suite (shared_api_suite.hpp) on wide affine forms, Chebyshev and min-range.
#include "shared_api_suite.hpp"

namespace {
using group_types =
    std::tuple<rc::affine<double, 32>,
               rc::affine<double, 16, rc::rounding::outward, rc::approx::min_range>>;
} // namespace

RANGECAST_SHARED_API_SUITE("affine 32, 16 min-range", group_types)
