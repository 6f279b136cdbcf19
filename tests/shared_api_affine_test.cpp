// The shared-API suite (shared_api_suite.hpp) on reduced and small affine forms.
#include "shared_api_suite.hpp"

namespace {
using group_types = std::tuple<rc::affine<double, 1>, rc::affine<double, 4>>;
} // namespace

RANGECAST_SHARED_API_SUITE("affine 1, 4", group_types)
