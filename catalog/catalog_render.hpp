// catalog/catalog_render.hpp: a Table 1 surface rendered by name, with the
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

/// The surface called `name` rendered with arithmetic A and o.rounding, in
/// scene *view, or without one in the surface's own view. Throws
/// std::invalid_argument for an unknown name.
template <arithmetic A>
frame render_catalog_as(std::string_view name, const render_options& o,
                        const scene* view = nullptr) {
  frame out;
  const bool found = surfaces::visit(name, [&](auto surface) {
    const scene s = view ? *view : surface.view();
    out = o.rounding == rounding_mode::none
              ? render<number_type_t<A, rounding::none>>(surface, s, o)
              : render<number_type_t<A, rounding::outward>>(surface, s, o);
  });
  if (!found) throw std::invalid_argument("unknown surface '" + std::string(name) + "'");
  return out;
}

extern template frame render_catalog_as<arithmetic::ia>(std::string_view, const render_options&,
                                                        const scene*);
extern template frame render_catalog_as<arithmetic::aa>(std::string_view, const render_options&,
                                                        const scene*);
extern template frame render_catalog_as<arithmetic::raa>(std::string_view, const render_options&,
                                                         const scene*);

namespace detail {
inline frame render_catalog(std::string_view name, const render_options& o, const scene* view) {
  switch (o.arith) {
  case arithmetic::ia:
    return render_catalog_as<arithmetic::ia>(name, o, view);
  case arithmetic::aa:
    return render_catalog_as<arithmetic::aa>(name, o, view);
  case arithmetic::raa:
    break;
  }
  return render_catalog_as<arithmetic::raa>(name, o, view);
}
} // namespace detail

/// The surface called `name` rendered in its own view with o.arith and o.rounding.
inline frame render_catalog(std::string_view name, const render_options& o) {
  return detail::render_catalog(name, o, nullptr);
}

/// The same in scene `view` (its box, camera and light) instead of the
/// surface's own: the same ray casters, another picture (bench/speed's
/// orthographic rows, Fidget's heightmap grid).
inline frame render_catalog(std::string_view name, const render_options& o, const scene& view) {
  return detail::render_catalog(name, o, &view);
}

/// The same under rounding r, whatever o.rounding says (the benchmarks and
/// tests render under outward rounding).
inline frame render_catalog(std::string_view name, render_options o, rounding_mode r) {
  o.rounding = r;
  return render_catalog(name, o);
}

/// In scene `view`, under rounding r.
inline frame render_catalog(std::string_view name, render_options o, const scene& view,
                            rounding_mode r) {
  o.rounding = r;
  return render_catalog(name, o, view);
}

} // namespace rangecast::examples
