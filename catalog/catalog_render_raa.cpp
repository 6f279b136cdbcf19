// The Table 1 ray casters for arithmetic::raa (see catalog_render.hpp).
#include "catalog_render.hpp"

template rangecast::frame rangecast::examples::render_catalog_as<rangecast::arithmetic::raa>(
    std::string_view, const rangecast::render_options&, const rangecast::scene*);
