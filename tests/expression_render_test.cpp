// Tests for rangecast/expression.hpp against the catalog: each Table 1
// surface parsed from its equation text renders exactly the frame its
// compiled call operator renders (depth, status, cost, colour and normal
// fallback of every pixel), in IA, AA and reduced AA (the compiled side by
// the renderer's own ray casters, rangecast_catalog), by the pure method and
// by interval Newton. The catalog's call operators compute what the tape
// computes (surfaces.hpp), so in AA even the noise symbols agree.
#include "catch.hpp"

#include "catalog_render.hpp"

#include <rangecast/expression.hpp>
#include <rangecast/raycast.hpp>
#include <rangecast/surfaces.hpp>

#include <cstring>
#include <vector>

using namespace rangecast;

namespace {

template <class T>
bool same_bytes(const std::vector<T>& a, const std::vector<T>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(T)) == 0;
}

} // namespace

TEST_CASE("a parsed Table 1 equation renders the compiled surface's frame",
          "[expression][render]") {
  for (const arithmetic a : {arithmetic::ia, arithmetic::aa, arithmetic::raa})
    for (const root_method method : {root_method::pure, root_method::hybrid_newton}) {
      render_options o;
      o.width = o.height = 24;
      o.arith = a;
      o.method = method;
      o.threads = 2;
      surfaces::for_each([&](auto surface) {
        INFO(surface.name << ", " << to_string(a) << ", " << to_string(method));
        // The compiled surface through the renderer's own ray casters.
        const frame compiled = examples::render_catalog(surface.name, o, rounding_mode::outward);
        const frame tape = render<rounding::outward>(parse(surface.equation), surface.view(), o);
        CHECK(compiled.totals.hits > 0);
        CHECK(same_bytes(tape.depth, compiled.depth));
        CHECK(same_bytes(tape.status, compiled.status));
        CHECK(same_bytes(tape.cost, compiled.cost));
        CHECK(same_bytes(tape.color, compiled.color));
        CHECK(same_bytes(tape.singular, compiled.singular));
      });
    }
}
