// Tests for rangecast/roots.hpp: first_root on roots at the ends of the
// domain, one-point domains, near misses and no roots, for every number
// type, method and (for AA) narrowing.
#include "catch.hpp"

#include "roots_support.hpp"

// ---- roots on the ends of the domain ----

TEMPLATE_LIST_TEST_CASE("a root exactly at a or at b is found", "[roots]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const double tol = tolerance_for<X>;
  struct task {
    const char* name;
    std::function<first_root_result<T>(const root_options&)> run;
    double a, b, root;
  };
  const auto line = [](auto t) { return t - 1; };
  const auto square = [](auto t) { return sqr(t) - 4; };
  const std::vector<task> tasks = {
      {"t - 1 on [1, 2]", [&](const root_options& o) { return first_root<X>(line, 1, 2, o); }, 1, 2,
       1},
      {"t - 1 on [0, 1]", [&](const root_options& o) { return first_root<X>(line, 0, 1, o); }, 0, 1,
       1},
      {"t^2 - 4 on [2, 3]", [&](const root_options& o) { return first_root<X>(square, 2, 3, o); },
       2, 3, 2},
      {"t^2 - 4 on [0, 2]", [&](const root_options& o) { return first_root<X>(square, 0, 2, o); },
       0, 2, 2},
      {"t^2 - 4 on [2, 2]", [&](const root_options& o) { return first_root<X>(square, 2, 2, o); },
       2, 2, 2},
  };
  for (const task& k : tasks)
    for (const root_options& o : configurations<X>(tol)) {
      INFO(k.name << ", " << describe<X>(o));
      const auto r = k.run(o);
      // Without rounding control the inclusion on the last piece may miss
      // a root exactly at b by rounding (seen for AA' on t^2 - 4).
      if (!X::rounding_type::encloses && !r.root) continue;
      check_root<X>(r.root, k.root, tol);
      CHECK(k.a <= double(r.root->enclosure.lower()));
      CHECK(double(r.root->enclosure.upper()) <= k.b);
      // f(end) = 0 exactly gives no sign, interval Newton cannot put the
      // root strictly inside the piece, and no point past the domain's end
      // is signed: the root is not verified. Without rounding control the
      // point enclosure at the root is [0, 0] itself, a proof.
      if (X::rounding_type::encloses)
        CHECK(str(r.root->status) == "tolerance");
      else
        CHECK((str(r.root->status) == "tolerance" || str(r.root->status) == "verified"));
    }
}

TEMPLATE_LIST_TEST_CASE("a one-point domain is a root or nothing", "[roots]", all_types) {
  using X = TestType;
  for (const root_options& o : configurations<X>(tolerance_for<X>)) {
    INFO(describe<X>(o));
    const auto r = first_root<X>([](auto t) { return t - 1; }, 1, 1, o);
    REQUIRE(r.root);
    CHECK(r.root->t == 1);
    CHECK(!first_root<X>([](auto t) { return t - 1; }, 2, 2, o).root);
  }
}

// ---- near misses and no roots ----

TEMPLATE_LIST_TEST_CASE("a near miss is never a verified root", "[roots][near-miss]", all_types) {
  using X = TestType;
  using T = typename X::value_type;
  const auto verifications = {true, false};
  SECTION("tolerance 1e-9: every type proves there is no root") {
    for (const bool verify : verifications)
      for (const root_options& o : configurations<X>(1e-9, verify)) {
        INFO(describe<X>(o));
        CHECK(!first_root<X>(near_miss_f, 0, 3, o).root);
        CHECK(all_roots<X>(near_miss_f, 0, 3, o).roots.empty());
      }
  }
  SECTION("tolerance 1e-4: IA's tight sqr proves no root, AA's cannot") {
    for (const bool verify : verifications)
      for (const root_options& o : configurations<X>(1e-4, verify)) {
        INFO(describe<X>(o));
        const auto r = first_root<X>(near_miss_f, 0, 3, o);
        if constexpr (interval_number<X>) {
          CHECK(!r.root);
        } else {
          // AA's square reaches 2|c|r below its centre: at width 1e-4 the
          // piece around 1 stays, and f is not monotone there.
          REQUIRE(r.root);
          INFO("enclosure " << r.root->enclosure);
          CHECK(str(r.root->status) == "tolerance");
          CHECK_FALSE(r.root->unique);
          // Unverified, the first piece AA could not exclude may lie a few
          // tolerances before 1.
          if (verify) CHECK(encloses<X>(r.root->enclosure, 1.0));
          CHECK(std::abs(double(r.root->t) - 1) <= (verify ? 1e-4 : 1e-3));
        }
      }
  }
  SECTION("tolerance 1e-4, the minimum just past b: monotonicity decides") {
    // f decreases on [0, 0.99999] to 1.01e-10: AA cannot exclude the last
    // pieces, but f is monotone there with no sign change. Verification
    // and the hybrid methods' derivative test see it; unverified pure AA
    // reports what it could not exclude.
    for (const bool verify : verifications)
      for (const root_options& o : configurations<X>(1e-4, verify)) {
        INFO(describe<X>(o));
        const auto r = first_root<X>(near_miss_f, 0, T(0.99999), o);
        const bool unexcluded = affine_form<X> && !verify && o.method == root_method::pure;
        REQUIRE(r.root.has_value() == unexcluded);
        if (r.root) CHECK(str(r.root->status) == "tolerance");
      }
  }
}

TEMPLATE_LIST_TEST_CASE("no root: nullopt", "[roots]", all_types) {
  using X = TestType;
  for (const bool verify : {true, false})
    for (const root_options& o : configurations<X>(tolerance_for<X>, verify)) {
      INFO(describe<X>(o));
      CHECK(!first_root<X>([](auto t) { return sqr(t) + 1; }, -3, 3, o).root);
      CHECK(!first_root<X>([](auto t) { return exp(t); }, -3, 3, o).root);
      CHECK(!first_root<X>([](auto t) { return sqrt(t - 5) + 1; }, 0, 3, o).root);
      CHECK(all_roots<X>([](auto t) { return sqr(t) + 1; }, -3, 3, o).roots.empty());
    }
}
