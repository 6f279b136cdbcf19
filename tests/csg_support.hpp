// tests/csg_support.hpp: random CSG models as equation text, for the tests
// of shrinking tapes (tape_test: the tapes; raycast_shrink_test: renders).
#pragma once

#include "test_support.hpp"

#include <cstdio>
#include <string>

namespace rctest {

inline std::string number(double c) {
  char text[40];
  std::snprintf(text, sizeof text, "%.17g", c);
  return c < 0 ? "(" + std::string(text) + ")" : std::string(text);
}

/// A primitive: a sphere's distance, a plane, or a quadric; about a unit
/// in size, somewhere in [-1, 1]^3.
inline std::string primitive(rng& g) {
  const std::string cx = number(g.uniform(-1, 1)), cy = number(g.uniform(-1, 1)),
                    cz = number(g.uniform(-1, 1));
  switch (g.next() % 3) {
  case 0:
    return "sqrt((x - " + cx + ")^2 + (y - " + cy + ")^2 + (z - " + cz + ")^2) - " +
           number(g.uniform(0.1, 0.6));
  case 1:
    return number(g.uniform(-1, 1)) + "*x + " + number(g.uniform(-1, 1)) + "*y + " +
           number(g.uniform(-1, 1)) + "*z - " + number(g.uniform(-0.5, 0.5));
  default:
    return number(g.uniform(0.2, 2)) + "*(x - " + cx + ")^2 + " + number(g.uniform(-1, 2)) +
           "*(y - " + cy + ")^2 + " + number(g.uniform(0.2, 2)) + "*(z - " + cz + ")^2 - " +
           number(g.uniform(0.05, 0.5));
  }
}

/// A random CSG tree of `depth` levels: unions (min), intersections (max),
/// differences (max with a negation), and now and then a tie (the same
/// subtree on both sides) or two primitives that touch (x - c and c - x).
inline std::string csg(rng& g, int depth) {
  if (depth == 0) return primitive(g);
  const std::string a = csg(g, depth - 1);
  switch (g.next() % 6) {
  case 0:
    return "max(" + a + ", -(" + csg(g, depth - 1) + "))";
  case 1:
    return "max(" + a + ", " + csg(g, depth - 1) + ")";
  case 2:
    return "min(" + a + ", " + a + ")"; // a tie everywhere
  case 3: {
    const std::string c = number(g.uniform(-0.5, 0.5));
    return "min(" + a + ", max(x - " + c + ", " + c + " - x))"; // touching at x = c
  }
  default:
    return "min(" + a + ", " + csg(g, depth - 1) + ", " + csg(g, depth - 1) + ")";
  }
}

} // namespace rctest
