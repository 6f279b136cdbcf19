// Tests for what the headers promise at compile time: the number types,
// expression.hpp and record.hpp do not pull in <ostream> (io.hpp does), the
// concepts accept the callables the library runs on and refuse the others,
// the default number type, and the umbrella header.
#include <rangecast/affine.hpp>
#include <rangecast/dual.hpp>
#include <rangecast/expression.hpp>
#include <rangecast/interval.hpp>
#include <rangecast/record.hpp>
#include <rangecast/roots.hpp>

// Checked before anything else is included: libstdc++ defines _GLIBCXX_OSTREAM
// in <ostream> (other libraries have other guards; the check is libstdc++'s).
#if defined(__GLIBCXX__) && defined(_GLIBCXX_OSTREAM)
#error "a number type or expression header pulled in <ostream>: operator<< belongs in io.hpp"
#endif

#include "catch.hpp"

#include <rangecast/rangecast.hpp>

#include <string>
#include <type_traits>

using namespace rangecast;

namespace {

const auto good_f = [](auto t) { return sqr(t) - 2.0; };

} // namespace

TEST_CASE("the concepts accept what the library runs on and refuse the rest", "[headers]") {
  // Local: at namespace scope, Clang warns that callables used only in
  // decltype are unneeded (-Wunneeded-internal-declaration).
  const auto two_args = [](auto x, auto y) { return x * y; };
  const auto good_h = [](const auto& x, const auto& y, const auto& z) {
    return sqr(x) + sqr(y) + sqr(z) - 1.0;
  };
  const auto one_arg_h = [](const auto& x) { return x; };

  STATIC_REQUIRE(interval_number<interval<double>>);
  STATIC_REQUIRE(interval_number<interval<float, rounding::none>>);
  STATIC_REQUIRE_FALSE(interval_number<double>);
  STATIC_REQUIRE_FALSE(interval_number<affine<double>>);
  STATIC_REQUIRE(affine_number<affine<double, 1>>);
  STATIC_REQUIRE_FALSE(affine_number<interval<double>>);
  STATIC_REQUIRE_FALSE(affine_number<reduced_affine<double>>);
  STATIC_REQUIRE(reduced_affine_number<reduced_affine<double, 3>>);
  STATIC_REQUIRE(affine_form<reduced_affine<double>>);
  STATIC_REQUIRE(affine_form<affine<double, 4>>);
  STATIC_REQUIRE_FALSE(affine_form<interval<double>>);
  STATIC_REQUIRE(inclusion_number<interval<double>>);
  STATIC_REQUIRE(inclusion_number<affine<double, 16, rounding::none>>);
  STATIC_REQUIRE_FALSE(inclusion_number<dual<interval<double>>>);
  STATIC_REQUIRE_FALSE(inclusion_number<double>);

  STATIC_REQUIRE(root_function<decltype(good_f), interval<double>>);
  STATIC_REQUIRE(root_function<decltype(good_f), affine<double, 1>>);
  STATIC_REQUIRE_FALSE(root_function<decltype(two_args), interval<double>>);
  STATIC_REQUIRE_FALSE(root_function<decltype(good_f), double>);

  STATIC_REQUIRE(implicit_surface<decltype(good_h), affine<double, 1>>);
  STATIC_REQUIRE(implicit_surface<surfaces::mitchell, interval<double>>);
  STATIC_REQUIRE_FALSE(implicit_surface<decltype(one_arg_h), interval<double>>);
  STATIC_REQUIRE_FALSE(implicit_surface<decltype(good_f), interval<double>>);
}

TEST_CASE("first_root without a number type uses the default one", "[headers]") {
  STATIC_REQUIRE(std::is_same_v<default_number<double>, reduced_affine<double>>);
  const auto chosen = first_root(good_f, 0.0, 3.0);
  const auto named = first_root<default_number<>>(good_f, 0.0, 3.0);
  REQUIRE(chosen.root);
  REQUIRE(named.root);
  CHECK(chosen.root->t == named.root->t);
  CHECK(chosen.root->enclosure == named.root->enclosure);
  CHECK(chosen.stats.inclusion_evaluations() == named.stats.inclusion_evaluations());
  const auto all = all_roots([](auto t) { return sqr(t) - 1.0; }, -2.0, 2.0);
  CHECK(all.roots.size() == 2);
}

TEST_CASE("with_arithmetic turns the run-time choice into the type it names", "[headers]") {
  const auto name = [](auto number) {
    using X = typename decltype(number)::type;
    if constexpr (interval_number<X>)
      return 0;
    else if constexpr (reduced_affine_number<X>)
      return 1;
    else
      return int(X::capacity);
  };
  CHECK(with_arithmetic<rounding::outward>(arithmetic::ia, name) == 0);
  CHECK(with_arithmetic<rounding::outward>(arithmetic::raa, name) == 1);
  CHECK(with_arithmetic<rounding::outward>(arithmetic::aa, name) == 16);
  const auto rounds_outward = [](auto number) {
    return typename decltype(number)::type::rounding_type{}.encloses;
  };
  CHECK(with_arithmetic(arithmetic::aa, rounding_mode::outward, rounds_outward));
  CHECK_FALSE(with_arithmetic(arithmetic::ia, rounding_mode::none, rounds_outward));
}

TEST_CASE("the version in the header is the package's", "[headers][version]") {
  CHECK(std::string(RANGECAST_VERSION) == RANGECAST_PACKAGE_VERSION);
  CHECK(std::string(RANGECAST_VERSION) == std::to_string(RANGECAST_VERSION_MAJOR) + "." +
                                              std::to_string(RANGECAST_VERSION_MINOR) + "." +
                                              std::to_string(RANGECAST_VERSION_PATCH));
}
