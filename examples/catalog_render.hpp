// examples/catalog_render.hpp: a Table 1 surface rendered by name, with the
// arithmetic chosen at run time, compiled in one translation unit per
// arithmetic (catalog_render_ia.cpp, _aa, _raa) so that the renderer builds
// in parallel and no unit holds all eighteen ray casters of a rounding. The
// build compiles them once (the rangecast_catalog library) for the renderer,
// the benchmarks and the tests.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

namespace rangecast::examples {

/// The surface called `name` rendered in its own view with arithmetic A and
/// o.rounding. Throws std::invalid_argument for an unknown name.
template <arithmetic A>
frame render_catalog_as(std::string_view name, const render_options& o) {
  frame out;
  const bool found = surfaces::visit(name, [&](auto surface) {
    const auto view = surface.view();
    out = o.rounding == rounding_mode::none
              ? render<number_type_t<A, rounding::none>>(surface, view, o)
              : render<number_type_t<A, rounding::outward>>(surface, view, o);
  });
  if (!found) throw std::invalid_argument("unknown surface '" + std::string(name) + "'");
  return out;
}

extern template frame render_catalog_as<arithmetic::ia>(std::string_view, const render_options&);
extern template frame render_catalog_as<arithmetic::aa>(std::string_view, const render_options&);
extern template frame render_catalog_as<arithmetic::raa>(std::string_view, const render_options&);

/// The surface called `name` rendered with o.arith and o.rounding.
inline frame render_catalog(std::string_view name, const render_options& o) {
  switch (o.arith) {
  case arithmetic::ia:
    return render_catalog_as<arithmetic::ia>(name, o);
  case arithmetic::aa:
    return render_catalog_as<arithmetic::aa>(name, o);
  case arithmetic::raa:
    break;
  }
  return render_catalog_as<arithmetic::raa>(name, o);
}

/// The same under rounding r, whatever o.rounding says (the benchmarks and
/// tests render under outward rounding).
inline frame render_catalog(std::string_view name, render_options o, rounding_mode r) {
  o.rounding = r;
  return render_catalog(name, o);
}

} // namespace rangecast::examples
