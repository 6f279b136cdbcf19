// rangecast/rangecast.hpp: all of rangecast in one include.
//
// The number types, dual numbers and root finders need only the standard
// library; scene.hpp, raycast.hpp and surfaces.hpp need GLM. Include the
// headers one by one to pay for less:
//   interval.hpp affine.hpp            number types (scalar.hpp: the same API on double)
//   reduced_affine.hpp dual.hpp        reduced AA (few fixed symbols); value and derivatives
//   roots.hpp                          first_root, all_roots
//   expression.hpp tape.hpp            parse(): an equation as text, as a callable; its tape
//   record.hpp                         record(): a generic lambda of yours as an expression
//   scene.hpp raycast.hpp              box, camera, light; render()
//   surfaces.hpp                       the paper's Table 1
//   io.hpp                             operator<< for the number types
//   packet.hpp                         packet<X, N>: N values, one operation for all
//   version.hpp                        RANGECAST_VERSION
#pragma once

// The namespace's own comment, here: without one Doxygen checks no name at
// namespace scope (free functions, enumerations) for a comment.

/// @namespace rangecast
/// Everything the library offers; rangecast/rangecast.hpp lists which
/// header holds what. Nested: surfaces (the paper's Table 1), detail
/// (internals) and api (the qualified spelling of the shared functions,
/// scalar.hpp).

#include "affine.hpp"
#include "dual.hpp"
#include "expression.hpp"
#include "interval.hpp"
#include "io.hpp"
#include "packet.hpp"
#include "raycast.hpp"
#include "record.hpp"
#include "reduced_affine.hpp"
#include "roots.hpp"
#include "rounding.hpp"
#include "scalar.hpp"
#include "scene.hpp"
#include "surfaces.hpp"
#include "tape.hpp"
#include "version.hpp"
