// Tests for bench/accuracy.hpp, bench/accuracy's one error measure: a
// frame of ours and the peer's depth map against a reference, pixel by
// pixel, in box heights; and the table's pick of a tool's fastest cell
// reaching an error, with its "not reached" cases. Hand-made frames and
// cells, no render and no timing.
#include "catch.hpp"

#include "accuracy.hpp"

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

using namespace rangecast;
using bench::cell;

namespace {

constexpr double miss_depth = std::numeric_limits<double>::infinity();

frame frame_of(std::vector<pixel_status> status, std::vector<double> depth) {
  frame f;
  f.width = int(status.size());
  f.height = 1;
  f.status = std::move(status);
  f.depth = std::move(depth);
  return f;
}

/// A cell of line `line` whose one timing is ms and whose error is error.
cell cell_of(std::size_t line, double setting, double ms, double error,
             std::size_t proven_hits_missed = 0) {
  cell c{line, setting, {ms}, 0, {}};
  c.errors.both_hit = 100;
  c.errors.mean_error = error;
  c.errors.only_reference = proven_hits_missed;
  return c;
}

bool of_line_zero(const cell& c) { return c.line == 0; }
std::string setting_name(const cell& c) { return "cell " + std::to_string(int(c.setting)); }

} // namespace

TEST_CASE("a frame's depth error is measured over the reference's proven pixels, in box heights") {
  using s = pixel_status;
  // Both hit; ours only; the reference's only; the reference unproven (left out).
  const frame reference =
      frame_of({s::verified, s::miss, s::verified, s::tolerance}, {1.0, miss_depth, 2.0, 3.0});
  const frame ours =
      frame_of({s::verified, s::tolerance, s::miss, s::verified}, {1.5, 0.5, miss_depth, 9.0});
  const bench::comparison c = bench::compare_frame(ours, reference, 2.0);
  CHECK(c.both_hit == 1);
  CHECK(c.only_config == 1);
  CHECK(c.only_reference == 1);
  CHECK(c.unproven_hits == 1); // the grazing hit; the pixel left out is not counted
  CHECK(c.hits() == 2);
  CHECK(c.mean_error == 0.25); // |1.5 - 1| over a box 2 high
  CHECK(c.max_error == 0.25);
  CHECK(bench::proof_text(c) == "1 of 2 hits unproven");
}

TEST_CASE("the peer's depths are read as the crossings' z and measured the same way") {
  using s = pixel_status;
  // Four columns of ten voxels over z in [0, 1]; the eye at z = 2.
  const bench::fidget_grid grid{box{{-1, -1, 0}, {1, 1, 1}}, 4, 10, true};
  const double eye_z = 2;
  // Crossings at z = 0.45, 0.45, 0.85 and a proven miss.
  const frame reference = frame_of({s::verified, s::verified, s::verified, s::miss},
                                   {eye_z - 0.45, eye_z - 0.45, eye_z - 0.85, miss_depth});
  // Depth 5: between voxels 4 and 5, z = 0.45 exactly; depth 6: a voxel
  // higher; depth 10, Fidget's clamp: voxel 9 or 8, the nearer (0.85) read.
  const std::vector<std::uint32_t> depths = {5, 6, 10, 0};
  const bench::comparison c = bench::compare_peer(depths, grid, reference, eye_z);
  CHECK(c.both_hit == 3);
  CHECK(c.only_config == 0);
  CHECK(c.only_reference == 0);
  CHECK(c.unproven_hits == 3);
  CHECK(c.max_error == Approx(0.1));
  CHECK(c.mean_error == Approx(0.1 / 3));
  CHECK(bench::proof_text(c) == "no hit proven");

  // A column the peer misses where the reference proves a hit.
  const bench::comparison missed = bench::compare_peer({5, 0, 10, 0}, grid, reference, eye_z);
  CHECK(missed.only_reference == 1);
  CHECK(missed.both_hit == 2);
}

TEST_CASE("the fastest cell of a tool reaching an error, and the errors it cannot reach") {
  const std::vector<cell> cells = {
      cell_of(0, 1, 1.0, 1e-2),    cell_of(0, 2, 2.0, 1e-4), cell_of(0, 3, 3.0, 1e-6),
      cell_of(0, 4, 0.5, 1e-9, 2), // misses proven hits: never counts as reaching
      cell_of(1, 5, 0.1, 1e-8),    // another tool's
  };
  CHECK(bench::fastest_reaching(cells, 1e-3, of_line_zero) == &cells[1]);
  CHECK(bench::fastest_reaching(cells, 1e-4, of_line_zero) == &cells[1]); // at most the target
  CHECK(bench::fastest_reaching(cells, 1e-5, of_line_zero) == &cells[2]);
  CHECK(bench::fastest_reaching(cells, 1e-7, of_line_zero) == nullptr);
  CHECK(bench::most_accurate(cells, of_line_zero) == &cells[2]);

  CHECK(bench::reach_entry(cells, 1e-3, of_line_zero, setting_name) ==
        "cell 2: 2 ms, 1.0e-04, every hit proven");
  CHECK(bench::reach_entry(cells, 1e-7, of_line_zero, setting_name) ==
        "not reached (best cell 3: 3 ms, 1.0e-06)");

  const std::vector<cell> all_wrong = {cell_of(0, 1, 1.0, 1e-9, 1), cell_of(0, 2, 2.0, 0, 3)};
  CHECK(bench::reach_entry(all_wrong, 1e-3, of_line_zero, setting_name) ==
        "not reached (every setting misses proven hits)");
}
