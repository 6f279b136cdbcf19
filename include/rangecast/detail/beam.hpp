// rangecast/detail/beam.hpp: beam casting, the tile pass in front of the
// per-ray search (raycast.hpp runs it; include that).
//
// A tile of pixels [i0, i1) x [j0, j1) and a depth range [s0, s1] along the
// camera's forward axis F is a frustum chunk: P = E + s (F + u R + v U), u
// and v over the tile's pixel centres. One inclusion of h over the chunk that
// excludes 0 proves that no ray of the tile meets the surface there: in IA on
// the hull of the chunk, in AA with s, u and v as three noise symbols of one
// form, so that h's dependence on each is tracked (the bilinear s u, s v
// terms and the rest go to new error), and the paper's parallelogram narrows
// s for the whole tile. Each tile pushes such a proven-empty front through
// depth, splits into four where it stalls, and hands each pixel the front of
// the smallest tile that holds it: the pixel's own search starts there.
// Every depth skipped was proven empty, so every pixel's answer is the
// per-ray answer to within the tolerance.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <optional>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>
#include <vector>

#include <glm/glm.hpp>

#include "../affine.hpp"
#include "../interval.hpp"
#include "../reduced_affine.hpp"
#include "../roots.hpp"
#include "../scene.hpp"
#include "../tape.hpp"

namespace rangecast::detail {

/// The number type a tile is evaluated in: the search's own, but for
/// reduced AA, whose one symbol would track depth alone, three (s, u, v).
template <class X>
struct beam_number {
  using type = X;
};
template <class T, std::size_t N, class R, class A>
requires(N < 3) struct beam_number<affine<T, N, R, A>> {
  using type = affine<T, 3, R, A>;
};
template <class T, std::size_t K, class R, class A>
requires(K < 3) struct beam_number<reduced_affine<T, K, R, A>> {
  using type = reduced_affine<T, 3, R, A>;
};
template <class X>
using beam_number_t = typename beam_number<X>::type;

/// The largest |u| or |v| (a pixel centre on the image plane at unit depth,
/// in units of R and U) of a frame the tile pass serves: there the slack
/// below stays far under 1 and every dir . F far above its enclosure's
/// width. A wider frame (a view within 2e-6 degrees of 180, or a wider one
/// on a very wide image) is cast per ray: its beams would be pencils along R.
inline constexpr double beam_max_plane_coordinate = 0x1p26;

/// How far, on each axis, a pixel's ray direction as its own search uses it,
/// taken to unit depth (dir / (dir . F)), can lie from F + u R + v U, for
/// every pixel with |u| <= max_u and |v| <= max_v: the slack the tile pass
/// adds to its rays' directions, so that its chunks hold every point the
/// pixels' searches evaluate. F, R, U, u and v are the doubles both passes
/// use; dir is what image_plane::direction computes from them. +inf where
/// the bound does not hold (g >= 1/4 below).
///
/// With u_r = eps / 2, W = F + u R + v U exactly, a_k = |F_k| + |u| |R_k| +
/// |v| |U_k|, m = 1 + |u| + |v| and L = max(|F|^2, |R|^2, |U|^2), so that
/// |W_k| <= a_k <= sqrt(L) m:
///  - direction computes w_k within gamma_3 a_k of W_k (fused or not) and
///    dir_k = w_k c (1 + theta_k), |theta_k| <= u_r, for one scalar c > 0,
///    whose own error cancels: dir / (dir . F) = N / (N . F), N_k = w_k (1 +
///    theta_k) = W_k + nu_k, |nu_k| <= kappa a_k, kappa = (1 + u_r) gamma_3 + u_r;
///  - N . F = W . F + nu . F = 1 + eta + xi, where eta = (F . F - 1) + u F . R
///    + v F . U, |eta| <= delta m (delta: the basis' largest defect, enclosed
///    here from the doubles), and |xi| <= kappa sum_k a_k |F_k| <= kappa L m;
///  - N_k / (N . F) - W_k = (nu_k - W_k (eta + xi)) / (1 + eta + xi), so at
///    most sqrt(L) m (kappa + g) / (1 - g), with g = (delta + kappa L) m.
/// The slack grows as m^2: a 179-degree view's corners have m near 230.
/// (A class: the basis' part, delta and L, is enclosed once per frame's
/// basis; each tile then pays for m alone.)
class direction_slack {
public:
  direction_slack(const glm::dvec3& f, const glm::dvec3& r, const glm::dvec3& up) noexcept {
    const auto dot = [](const glm::dvec3& a, const glm::dvec3& b) {
      return safe(a.x) * safe(b.x) + safe(a.y) * safe(b.y) + safe(a.z) * safe(b.z);
    };
    const auto magnitude = [](const safe& x) { return std::max(-x.lower(), x.upper()); };
    const safe ff = dot(f, f), rr = dot(r, r), uu = dot(up, up);
    const safe delta(std::max({magnitude(ff - 1.0), magnitude(dot(f, r)), magnitude(dot(f, up))}));
    l_ = safe(std::max({ff.upper(), rr.upper(), uu.upper()}));
    const safe unit_roundoff(std::numeric_limits<double>::epsilon() / 2);
    const safe gamma3 = 3.0 * unit_roundoff / (1.0 - 3.0 * unit_roundoff);
    kappa_ = (1.0 + unit_roundoff) * gamma3 + unit_roundoff;
    per_m_ = delta + kappa_ * l_;
    root_l_ = sqrt(l_);
  }

  /// The slack for every pixel with |u| <= max_u and |v| <= max_v.
  double operator()(double max_u, double max_v) const noexcept {
    const safe m = 1.0 + safe(std::abs(max_u)) + safe(std::abs(max_v));
    const safe g = per_m_ * m;
    if (!(g.upper() < 0.25)) return std::numeric_limits<double>::infinity();
    return (root_l_ * m * (kappa_ + g) / (1.0 - g)).upper();
  }

private:
  using safe = interval<double>;
  safe l_, kappa_, per_m_, root_l_; // L, kappa, delta + kappa L, sqrt(L)
};

/// For parallel rays (an orthographic view): a pixel's ray starts at o,
/// computed in doubles as E + u R + v U, and runs along dir = F, the same
/// double vector. A chunk holds the points E + u R + v U + s D, D = F / (F . F)
/// (s = t (dir . F) is the depth): how far, on each axis, the points a
/// pixel's search evaluates, o + t dir, can lie from those.
///  - dir / (dir . F) - F = F (1 / (F . F) - 1): the direction's slack,
///    from F . F enclosed from the doubles.
///  - o_k, two products and two sums, lies within gamma_3 (|E_k| + |u| |R_k|
///    + |v| |U_k|) of E_k + u R_k + v U_k (fused or not): the origin's
///    slack, twice that, for every pixel with |u| <= max_u and |v| <= max_v.
class parallel_slack {
public:
  parallel_slack(const glm::dvec3& e, const glm::dvec3& f, const glm::dvec3& r,
                 const glm::dvec3& up) noexcept
      : e_(e), r_(r), up_(up) {
    const safe ff = safe(f.x) * f.x + safe(f.y) * f.y + safe(f.z) * f.z;
    const safe defect = safe(1.0) / ff - 1.0;
    const double d = std::max(-defect.lower(), defect.upper());
    for (int k = 0; k < 3; ++k)
      direction_ = std::max(direction_, (safe(std::abs(f[k])) * d).upper());
  }

  /// The slack of D, on every axis.
  double direction() const noexcept { return direction_; }
  /// The slack of the origins of every pixel with |u| <= max_u, |v| <= max_v.
  double origin(double max_u, double max_v) const noexcept {
    const safe unit_roundoff(std::numeric_limits<double>::epsilon() / 2);
    const safe gamma3 = 3.0 * unit_roundoff / (1.0 - 3.0 * unit_roundoff);
    double worst = 0;
    for (int k = 0; k < 3; ++k) {
      const safe reach = safe(std::abs(e_[k])) + safe(std::abs(max_u)) * std::abs(r_[k]) +
                         safe(std::abs(max_v)) * std::abs(up_[k]);
      worst = std::max(worst, (2.0 * gamma3 * reach).upper());
    }
    return worst;
  }

private:
  using safe = interval<double>;
  glm::dvec3 e_, r_, up_;
  double direction_ = 0;
};

/// A rectangle of pixels [i0, i1) x [j0, j1).
struct pixel_tile {
  int i0, j0, i1, j1;
  int width() const noexcept { return i1 - i0; }
  int height() const noexcept { return j1 - j0; }
  /// Where pixel (i, j) of the tile is in row-major order within it.
  std::size_t index(int i, int j) const noexcept {
    return std::size_t(j - j0) * std::size_t(width()) + std::size_t(i - i0);
  }
};

/// One pixel's ray as the tile pass sees it.
struct beam_ray {
  glm::dvec3 dir{0.0};            ///< the unit direction, as the per-ray search uses it
  double t0 = 0, t1 = -1;         ///< its search domain; t0 > t1: none (it misses the box)
  interval<double> forward{1.0};  ///< dir . F, enclosed: depth s = t (dir . F)
  double s0 = 0, s1 = -1;         ///< the depths of t0 and t1, rounded outward
  double front = 0;               ///< every depth s below this is proven empty
  double reach = 0;               ///< the end of the last chunk not proven empty
  double shared_cost = 0;         ///< the tile inclusions shared out to this pixel
  double shared_instructions = 0; ///< and the tape instructions they ran
  /// The tile's form proved that [front, reach] holds the ray's first root
  /// (pixel_band::narrow): f has opposite signs, strictly, just before and
  /// just after it, inside the ray's domain, and is continuous in between.
  bool root_in_band = false;
  /// The level of the tile whose front it got: 1 the top tile, 2 a quarter
  /// of it, ...; 0 before the pass.
  std::uint8_t tile_level = 0;

  beam_ray() = default;
  /// A ray of unit direction dir that misses the box: nothing to search.
  explicit beam_ray(const glm::dvec3& dir) noexcept : dir(dir) {}
  /// The ray of unit direction dir searched on [t0, t1] (0 <= t0 <= t1), F
  /// the camera's forward axis: its depths along F.
  beam_ray(const glm::dvec3& dir, double t0, double t1, const glm::dvec3& f) noexcept
      : dir(dir), t0(t0), t1(t1) {
    // dir . F to within a few rounding errors of its parts (Higham's gamma_3).
    const glm::dvec3 p = dir * f;
    const double q = p.x + p.y + p.z, e = 8 * std::numeric_limits<double>::epsilon() *
                                          (std::abs(p.x) + std::abs(p.y) + std::abs(p.z));
    forward = interval<double>(q - e, q + e);
    // 0 <= t0 <= t1, and dir . F >= 1 / |F + u R + v U| > 0, far above its
    // enclosure's width wherever beams serve (beams_serve): one product per end.
    s0 = rounding::outward::down(t0 * forward.lower());
    s1 = rounding::outward::up(t1 * forward.upper());
  }

  bool active() const noexcept { return t0 <= t1; }
  /// What is left of the ray for its own search once the tile pass is done:
  /// [from, to], looked at first up to first_end (the surface the tile could
  /// not exclude lies before it, unless the front stopped at the budget).
  /// Empty (from > to) where the front passed the ray's exit: the whole ray
  /// was proven empty. Otherwise from <= first_end <= to.
  struct remainder {
    double from, first_end, to;
    bool empty() const noexcept { return !(from <= to); }
  };
  remainder rest() const noexcept {
    const double from = std::max(t0, (interval<double>(front) / forward).lower());
    if (!(from <= t1)) return {from, t1, t1};
    const double end = (interval<double>(reach) / forward).upper();
    return {from, end < t1 ? std::max(end, from) : t1, t1}; // a NaN end: the whole rest
  }
};

/// How a tile's front advances and when tiles stop splitting, chosen by
/// measurement on the Table 1 surfaces (instructions per frame under
/// callgrind at 256x256, reduced AA): 16 x 16 tiles split down to 4 x 4
/// cost a fifth of the tile inclusions of 2 x 2 and, with each pixel's own
/// narrowing of the last chunk (narrow_pixel), lose nothing in the pixels'
/// searches; 8 x 8 leaves Mitchell's silhouette twice as dear; stalling at
/// twice the tile's width beat once (Torus, Sphere) and thrice (Steiner).
struct beam_settings {
  int top = 16;     ///< the side of the tiles the image is cut into
  int smallest = 4; ///< tiles at most this wide stop splitting and hand over
  /// A tile stalls (and splits) when its depth step falls below this many
  /// times its width across the rays: the inclusion is then dominated by
  /// the width, and only a narrower tile can do better.
  double stall = 2.0;
  std::size_t budget = 48; ///< inclusions per tile at most, before it hands over
};

/// A depth range [lo, hi] of a tile's frustum not yet proven empty, with
/// the surface its chunks run: h's tape shrunk to the chunk it was split
/// from. `owner` is the tile level whose own splitting made it and `depth`
/// its place in that level's tapes (tile_tapes).
struct tile_piece {
  double lo, hi;
  tape_ref h;
  int owner, depth;
};

/// What some chunk inclusions of a tile cost: their number and the tape
/// instructions they ran (0 for a surface without a tape).
struct tile_cost {
  std::size_t evaluations = 0, instructions = 0;
};

/// What one thread keeps for the tile pass over a tape with min and max:
/// per tile level, the pieces ahead of the tile being cast and the tapes
/// its splits shrank; reused for every tile.
struct tile_tapes {
  std::vector<std::vector<tile_piece>> stacks; ///< per level: the pieces ahead, front last
  std::vector<std::vector<tape>> shrunk;       ///< per level: its splits' tapes, by depth
};

/// The form of the last chunk a tile could not exclude, in B, and what its
/// symbols stand for: s = sc + sr e_s, u = uc + ur e_u, v = vc + vr e_v.
template <class B>
struct chunk_form {
  using symbol = decltype(input_symbol<B>(0));
  B f{};
  std::array<symbol, 3> symbols{}; ///< e_s, e_u, e_v
  double s0 = 0, s1 = 0, sc = 0, sr = 0, uc = 0, ur = 0, vc = 0, vr = 0;
  bool valid = false;
  /// f is bounded on the chunk and clipped no operand to its domain: h is
  /// continuous there, so a sign change proves a root.
  bool continuous = false;
};

/// A pixel's own part of the last chunk its tile could not exclude (AA).
/// With e_u and e_v fixed at its ray, |f0 + fs e_s + fu e_u + fv e_v| <= R
/// (the other symbols' radius) bounds e_s for that ray alone, as the
/// paper's parallelogram does for one ray. In depth s = sc + sr e_s that
/// band is
///   s = A - Du (u - uc) - Dv (v - vc) +- W,
/// with K = sr / fs, A = sc - K f0, Du = K fu / ur, Dv = K fv / vr and
/// W = |K| R: a constant, a term per column and a term per row. The tile
/// encloses those once (prepare, in interval arithmetic); each pixel then
/// adds three bounds per side, rounded outward, where a per-pixel
/// parallelogram took two dozen roundings and six divisions (a tenth of a
/// Sphere frame). Its front moves to where the band starts, its reach to
/// where it ends (past the chunk if the band misses it).
template <class B>
class pixel_band {
public:
  /// The band of chunk c over the pixels of t, whose columns' and rows'
  /// centres are u[i] and v[j]; false where c's form does not depend on
  /// depth (fs = 0) or K overflows: then no pixel is narrowed.
  bool prepare(const chunk_form<B>& c, const pixel_tile& t, const double* u, const double* v) {
    using safe = interval<double>;
    const double fs = c.f.coefficient(c.symbols[0]), fu = c.f.coefficient(c.symbols[1]),
                 fv = c.f.coefficient(c.symbols[2]);
    if (!(fs != 0 && std::abs(fs) < inf && std::abs(fu) < inf && std::abs(fv) < inf)) return false;
    const safe k = safe(c.sr) / safe(fs);
    if (!k.is_bounded()) return false;
    const safe a = safe(c.sc) - k * safe(c.f.center()), w = abs(k) * safe(rest_radius(c));
    const safe lo = a - w, hi = a + w;
    if (!lo.is_bounded() || !hi.is_bounded()) return false;
    s0_ = c.s0;
    s1_ = c.s1;
    continuous_ = c.continuous;
    lo_ = lo.lower();
    hi_ = hi.upper();
    // One axis: -K f_axis / radius (x - centre) for each pixel's x; 0 for a
    // single column or row (radius 0: every x is the centre).
    const auto axis = [&k](double f, double centre, double radius, const double* x, int from,
                           int to, std::vector<double>& out_lo, std::vector<double>& out_hi) {
      out_lo.assign(std::size_t(to - from), 0.0);
      out_hi.assign(std::size_t(to - from), 0.0);
      if (radius == 0 || f == 0) return true;
      const safe d = -(k * safe(f) / safe(radius));
      for (int n = from; n < to; ++n) {
        const safe term = d * (safe(x[n]) - safe(centre));
        if (!term.is_bounded()) return false;
        out_lo[std::size_t(n - from)] = term.lower();
        out_hi[std::size_t(n - from)] = term.upper();
      }
      return true;
    };
    return axis(fu, c.uc, c.ur, u, t.i0, t.i1, column_lo_, column_hi_) &&
           axis(fv, c.vc, c.vr, v, t.j0, t.j1, row_lo_, row_hi_);
  }

  /// Pixel (i, j) of tile t, the band's: its front and reach from the band.
  void narrow(beam_ray& r, const pixel_tile& t, int i, int j) const {
    using out = rounding::outward;
    const std::size_t column = std::size_t(i - t.i0), row = std::size_t(j - t.j0);
    const double band_lo = out::down(out::down(lo_ + column_lo_[column]) + row_lo_[row]);
    const double band_hi = out::up(out::up(hi_ + column_hi_[column]) + row_hi_[row]);
    double lo = std::max(s0_, band_lo), hi = std::min(s1_, band_hi);
    if (!(lo <= hi)) lo = hi = s1_; // no root of this ray in the chunk: past it
    if (hi < r.front) return;       // what is left of the chunk is proven empty already
    const bool from_band = r.front <= lo;
    r.front = std::max(r.front, lo);
    r.reach = std::max(r.front, hi);
    // Inside the chunk the form bounds f on this ray by c + fs e_s +- R:
    // below the band |c + fs e_s| > R with one sign, above it with the
    // other. A band strictly inside the chunk therefore has a point of each
    // sign around it, and with f continuous the first root past the front
    // lies in the band. The front and reach are then the band's own ends,
    // so that a domain [t0, t1] strictly around them holds both points
    // (checked where t is known: leaf_caster::first).
    r.root_in_band = continuous_ && s0_ < band_lo && band_hi < s1_ && from_band;
  }

private:
  static constexpr double inf = std::numeric_limits<double>::infinity();

  /// Sum |x_i| + d over the symbols other than the chunk's three, rounded up.
  static double rest_radius(const chunk_form<B>& c) {
    double r = c.f.error();
    std::size_t n = 0;
    if constexpr (affine_number<B>) {
      for (std::size_t k = 0; k < c.f.size(); ++k, ++n) {
        const auto [s, x] = c.f.term(k);
        if (s != c.symbols[0] && s != c.symbols[1] && s != c.symbols[2]) r += std::abs(x);
      }
    } else if constexpr (reduced_affine_number<B>) {
      for (std::size_t k = 3; k < B::symbols; ++k, ++n)
        r += std::abs(c.f.coefficient(k));
    }
    return rounding::outward::up(r * (1 + double(n + 2) * std::numeric_limits<double>::epsilon()));
  }

  double s0_ = 0, s1_ = 0;                                      ///< the chunk's depths
  bool continuous_ = false;                                     ///< chunk_form::continuous
  double lo_ = 0, hi_ = 0;                                      ///< A -+ W, enclosed
  std::vector<double> column_lo_, column_hi_, row_lo_, row_hi_; ///< -Du (u - uc), -Dv (v - vc)
};

/// The tile pass of one top-level tile: B is the number type of the chunk
/// inclusions, H the surface. A surface without min and max (or one not
/// shrunk) runs the march below: each tile's front advances by a depth step
/// that doubles where chunks are excluded and halves where not. A tape with
/// min and max, given `tapes`, runs the split instead (descend_pieces):
/// each tile cuts the depths ahead into halves, front first, as the root
/// search cuts a ray, and every half runs the tape shrunk to the chunk it
/// was cut from, so that the chunks near the surface, and the pixels'
/// searches there, run the few branches that matter there. (A march's
/// chunks do not nest: it cannot hand a chunk's shrunk tape to the next.)
template <class B, class H>
class beam_pass {
  static constexpr bool shrinkable = std::same_as<H, tape_ref>;

public:
  /// E, F, R, U and each pixel's u, v give the chunks' frame: the pinhole's
  /// frusta P = E + s (F + u R + v U), or with `parallel` (an orthographic
  /// view, u and v in scene units) the boxes P = E + u R + v U + s F, whose
  /// width across the rays does not grow with depth. `clip`: the box chunks
  /// are cut to (IA only; null for the paper's [0, T]).
  beam_pass(const H& h, const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& right,
            const glm::dvec3& up, bool parallel, const double* u, const double* v, const box* clip,
            bool narrowing, const beam_settings& settings, tile_tapes* tapes = nullptr)
      : h_(h), eye_(eye), f_(forward), r_(right), up_(up), parallel_(parallel),
        slack_(forward, right, up), parallel_slack_(eye, forward, right, up), u_(u), v_(v),
        clip_(clip), narrowing_(narrowing), settings_(settings), tapes_(tapes) {}

  /// Whether the pass splits (a tape with min and max, with its buffers).
  bool splits() const noexcept {
    if constexpr (shrinkable)
      return tapes_ && h_.pieces && h_.code->choices() > 0;
    else
      return false;
  }

  /// Runs the pass over the pixels of `top`, whose rays are `rays` (row-major
  /// within top), setting each ray's front, reach, tile level and shared
  /// cost. Levels count from 1, the top tile's; its quarters are level 2.
  /// Each tile that hands its pixels over calls, in this order:
  ///  - leaf.first(tile, h): each pixel searches from its front to its
  ///    reach with h (the surface, or its tape shrunk there); true while
  ///    some pixel of the tile has found no root;
  ///  - leaf.next(tile, h, lo, hi, cost), while that holds: those pixels
  ///    search the depths [lo, hi] (past their reaches) with h, and share
  ///    `cost` (a tile_cost) of the chunk inclusions made for them;
  ///  - leaf.finish(tile, cost): the pixels without a root share `cost`.
  /// Every depth between those parts was proven empty. Returns the number
  /// of chunk inclusions evaluated.
  template <class Leaf>
  std::size_t run(const pixel_tile& top, std::span<beam_ray> rays, Leaf&& leaf) {
    top_ = top;
    rays_ = rays;
    evaluations_ = 0;
    if constexpr (shrinkable) {
      if (splits()) {
        // Sized once: a piece's tape is found by pointer, so no vector of
        // tapes may move. Each split costs an evaluation: no level has more
        // depths than the budget.
        std::size_t levels = 1;
        for (int w = settings_.top; w > settings_.smallest; w = (w + 1) / 2)
          ++levels;
        if (tapes_->stacks.size() < levels) {
          tapes_->stacks.resize(levels);
          tapes_->shrunk.resize(levels);
          for (auto& level : tapes_->shrunk)
            level.resize(settings_.budget + 1);
        }
        tapes_->stacks[0].assign(1, tile_piece{0.0, inf, h_, -1, 0});
        descend_pieces(top, 1, leaf);
        return evaluations_;
      }
    }
    descend(top, 0.0, -1, 1, leaf);
    return evaluations_;
  }

private:
  enum class chunk { empty, maybe };

  using symbol = typename chunk_form<B>::symbol;
  /// What every chunk of one tile shares: the directions of its rays,
  /// D = F + u R + v U over the tile's u and v (plus the slack of the
  /// pixels' rounded directions), in B, and for AA the symbols of s, u, v.
  /// Parallel rays: D = F (plus its slack), and their origins' offsets from
  /// E, u R + v U (plus theirs).
  struct tile_directions {
    B d[3], offset[3];
    interval<double> u, v;
    double slack = 0, origin_slack = 0, uc = 0, ur = 0, vc = 0, vr = 0;
    symbol es{}, eu{}, ev{};
  };

  static constexpr double inf = std::numeric_limits<double>::infinity();

  beam_ray& ray(int i, int j) const { return rays_[top_.index(i, j)]; }

  /// The depths the tile's rays search, [s_a, s_b]; false if none does.
  bool depth_range(const pixel_tile& t, double& s_a, double& s_b, int& active) const {
    s_a = std::numeric_limits<double>::infinity();
    s_b = -s_a;
    active = 0;
    for (int j = t.j0; j < t.j1; ++j)
      for (int i = t.i0; i < t.i1; ++i) {
        const beam_ray& r = ray(i, j);
        if (!r.active()) continue;
        ++active;
        s_a = std::min(s_a, r.s0);
        s_b = std::max(s_b, r.s1);
      }
    return active > 0;
  }

  /// The tile's width across its rays per unit depth (parallel rays: at
  /// every depth).
  double across(const pixel_tile& t) const {
    return std::max(u_[t.i1 - 1] - u_[t.i0], v_[t.j0] - v_[t.j1 - 1]);
  }
  /// The depth step below which the tile stalls at `depth`: `stall` times
  /// its width there (see beam_settings), or a trillionth of s_end.
  double stall_step(double width, double depth, double s_end) const {
    return std::max(settings_.stall * width * (parallel_ ? 1.0 : depth), 1e-12 * std::abs(s_end));
  }

  /// What the pass has cost so far.
  tile_cost cost_so_far() const noexcept {
    std::size_t run = 0;
    if constexpr (shrinkable)
      if (h_.pieces) run = h_.pieces->instructions;
    return {evaluations_, run};
  }
  static tile_cost since(const tile_cost& before, const tile_cost& now) noexcept {
    return {now.evaluations - before.evaluations, now.instructions - before.instructions};
  }

  bool smallest(const pixel_tile& t) const {
    return t.width() <= settings_.smallest && t.height() <= settings_.smallest;
  }

  /// Each pixel of t: its share of the tile's cost (among its `active`
  /// pixels), front, reach and level, and with `narrow`, its own part of
  /// the last chunk (pixel_band).
  void hand_over(const pixel_tile& t, const tile_cost& cost, int active, double front, double reach,
                 int level, bool narrow) {
    const double share = double(cost.evaluations) / active,
                 instructions = double(cost.instructions) / active;
    for (int j = t.j0; j < t.j1; ++j)
      for (int i = t.i0; i < t.i1; ++i) {
        beam_ray& r = ray(i, j);
        r.shared_cost += share;
        r.shared_instructions += instructions;
        r.front = front;
        r.reach = reach;
        r.root_in_band = false;
        r.tile_level = std::uint8_t(level);
        if (narrow && r.active()) band_.narrow(r, t, i, j);
      }
  }

  /// The quarters of t, each cast by `cast`.
  template <class Cast>
  static void quarters(const pixel_tile& t, Cast&& cast) {
    const int im = t.i0 + (t.width() + 1) / 2, jm = t.j0 + (t.height() + 1) / 2;
    for (const pixel_tile q : {pixel_tile{t.i0, t.j0, im, jm}, pixel_tile{im, t.j0, t.i1, jm},
                               pixel_tile{t.i0, jm, im, t.j1}, pixel_tile{im, jm, t.i1, t.j1}})
      if (q.i0 < q.i1 && q.j0 < q.j1) cast(q);
  }

  /// The march: the tile's front from `front` on, then its four quarters'
  /// (or its pixels' fronts, once it is small or its rays are all done).
  /// `step` is the depth step the parent stalled at (negative for the top
  /// tile), `level` t's (1 for the top tile).
  template <class Leaf>
  void descend(const pixel_tile& t, double front, double step, int level, Leaf& leaf) {
    double s_a, s_b;
    int active;
    if (!depth_range(t, s_a, s_b, active)) return;
    const tile_cost before = cost_so_far();
    double reach = s_b;
    last_.valid = false;
    const tile_directions rays = directions_of(t);
    const double s = advance(t, rays, std::max(front, s_a), s_b, reach, step);
    const bool done = s >= s_b, leaf_tile = smallest(t);
    bool narrow_pixels = false;
    if constexpr (!interval_number<B>)
      if (leaf_tile && !done && last_.valid) narrow_pixels = band_.prepare(last_, t, u_, v_);
    hand_over(t, since(before, cost_so_far()), active, s, reach, level, narrow_pixels);
    if (done || leaf_tile) {
      // The pixels search from their fronts: up to their reaches first (the
      // surface the tile could not exclude is there), then the rest.
      if (leaf.first(t, h_)) leaf.next(t, h_, -inf, inf, tile_cost{});
      leaf.finish(t, tile_cost{});
      return;
    }
    quarters(t, [&](const pixel_tile& q) { descend(q, s, step, level + 1, leaf); });
  }

  /// The split: the pieces of tile_tapes' stack at `level` (the parent's,
  /// copied; the last one nearest the eye) not proven empty over t, each
  /// front piece cut into halves until it is thin against the tile's width
  /// there (it stalls) or the budget is spent. Then the quarters go on from
  /// what is left; or, once t is small, its pixels search the stalled piece,
  /// and while some of them have found no root, the tile cuts on to its
  /// next stalled piece for them, front to back: depths behind every
  /// pixel's hit are never cut.
  template <class Leaf>
  void descend_pieces(const pixel_tile& t, int level, Leaf& leaf) {
    double s_a, s_b;
    int active;
    if (!depth_range(t, s_a, s_b, active)) return;
    std::vector<tile_piece>& stack = tapes_->stacks[std::size_t(level - 1)];
    // Only the depths t's own rays search.
    while (!stack.empty() && stack.back().hi < s_a)
      stack.pop_back();
    std::erase_if(stack, [&](const tile_piece& p) { return p.lo > s_b; });
    for (tile_piece& p : stack) {
      p.lo = std::max(p.lo, s_a);
      p.hi = std::min(p.hi, s_b);
    }
    const tile_cost before = cost_so_far();
    const tile_directions rays = directions_of(t);
    const bool leaf_tile = smallest(t);
    std::size_t spent = 0; // of the budget
    last_.valid = false;
    std::optional<tile_piece> front = cut_to_stall(t, rays, level, s_b, spent);
    if (!leaf_tile) {
      // The quarters take the stalled piece from the stack with the rest.
      if (front) stack.push_back(*front);
      const bool done = stack.empty();
      hand_over(t, since(before, cost_so_far()), active, done ? s_b : stack.back().lo,
                done ? s_b : stack.back().hi, level, false);
      if (done) {
        // Every ray of the tile proven empty: its pixels get their costs.
        leaf.first(t, h_);
        leaf.finish(t, tile_cost{});
        return;
      }
      quarters(t, [&](const pixel_tile& q) {
        tapes_->stacks[std::size_t(level)] = stack;
        descend_pieces(q, level + 1, leaf);
      });
      return;
    }
    bool narrow_pixels = false;
    if constexpr (!interval_number<B>)
      if (front && last_.valid) narrow_pixels = band_.prepare(last_, t, u_, v_);
    // Without a stalled piece (the budget spent, or all proven empty) the
    // pixels start on the stack's first piece, as it is.
    if (!front && !stack.empty()) {
      front = stack.back();
      stack.pop_back();
    }
    hand_over(t, since(before, cost_so_far()), active, front ? front->lo : s_b,
              front ? front->hi : s_b, level, narrow_pixels);
    bool pending = leaf.first(t, front ? front->h : h_);
    tile_cost cut_from = cost_so_far();
    while (pending && !stack.empty()) {
      cut_from = cost_so_far();
      std::optional<tile_piece> next = cut_to_stall(t, rays, level, s_b, spent);
      if (!next) {
        // The budget is spent (the pieces left go as they are), or the rest
        // was proven empty.
        if (stack.empty()) break;
        next = stack.back();
        stack.pop_back();
      }
      pending = leaf.next(t, next->h, next->lo, next->hi, since(cut_from, cost_so_far()));
      cut_from = cost_so_far();
    }
    leaf.finish(t, since(cut_from, cost_so_far()));
  }

  /// Cuts the pieces of `stack` (this tile's, at `level`) front first until
  /// one stalls: that one, its tape shrunk to it, or nullopt once the stack
  /// is empty or `spent` reaches the budget. Its tape lives in this level's
  /// tapes by depth: the pieces pending at one depth share one, and every
  /// deeper one is done before that depth's is written again.
  std::optional<tile_piece> cut_to_stall(const pixel_tile& t, const tile_directions& rays,
                                         int level, double s_b, std::size_t& spent) {
    std::vector<tile_piece>& stack = tapes_->stacks[std::size_t(level - 1)];
    std::vector<tape>& shrunk = tapes_->shrunk[std::size_t(level - 1)];
    const double width = across(t);
    tape_record& record = h_.pieces->record;
    for (; !stack.empty() && spent < settings_.budget; ++spent) {
      tile_piece p = stack.back();
      stack.pop_back();
      double lo = p.lo, hi = p.hi;
      ++evaluations_;
      const auto eval = [&](const auto& x, const auto& y, const auto& z) {
        h_.pieces->instructions += p.h.code->operations();
        return (*p.h.code)(x, y, z, record);
      };
      if (exclude_or_narrow(rays, lo, hi, eval) == chunk::empty) continue;
      const int depth = p.owner == level ? p.depth + 1 : 0;
      if (record.decided > 0) {
        tape& into = shrunk[std::size_t(depth)];
        p.h.code->shrink(record, into, h_.pieces->scratch);
        p.h = {&into, h_.pieces};
      }
      const double m = std::midpoint(lo, hi);
      if (hi - lo < stall_step(width, lo, s_b) || !(lo < m && m < hi)) {
        ++spent;
        return tile_piece{lo, hi, p.h, level, depth};
      }
      stack.push_back({m, hi, p.h, level, depth});
      stack.push_back({lo, m, p.h, level, depth});
    }
    return std::nullopt;
  }

  /// Pushes the proven-empty front from s towards s_end: the step grows
  /// while chunks are excluded and shrinks where they are not, until it is
  /// small against the tile's width there (the tile stalls). `reach` gets
  /// the end of the last chunk that was not excluded, `step` the step it
  /// stalled at (in: the parent's, where a quarter starts: about twice its
  /// own stall step, so that it neither wastes halvings nor overshoots).
  double advance(const pixel_tile& t, const tile_directions& rays, double s, double s_end,
                 double& reach, double& step) {
    const double width = across(t);
    if (step < 0) step = std::max(4 * stall_step(width, s, s_end), (s_end - s) / 4);
    step = std::max(step, 2 * stall_step(width, s, s_end));
    for (std::size_t n = 0; s < s_end && n < settings_.budget; ++n) {
      if (step < stall_step(width, s, s_end)) break;
      double lo = s, narrowed_hi = std::min(s + step, s_end);
      const double hi = narrowed_hi;
      ++evaluations_;
      if (exclude_or_narrow(rays, lo, narrowed_hi, h_) == chunk::empty) {
        s = hi;
        step *= 2;
        continue;
      }
      // Narrowing may prove a first part of the chunk empty: the front
      // moves there, and only a narrower chunk can go further.
      s = std::max(s, lo);
      reach = hi;
      step /= 2;
    }
    return std::min(s, s_end);
  }

  /// The directions of the rays of tile t (and of parallel rays, their
  /// origins' offsets), in B.
  tile_directions directions_of(const pixel_tile& t) const {
    using safe = interval<double>;
    tile_directions r;
    r.u = safe(u_[t.i0], u_[t.i1 - 1]);
    r.v = safe(v_[t.j1 - 1], v_[t.j0]);
    // The pixels' unit directions, divided by their forward parts, lie this
    // close to F + u R + v U: the rounding of forming and normalizing them.
    const double max_u = std::max(-r.u.lower(), r.u.upper()),
                 max_v = std::max(-r.v.lower(), r.v.upper());
    r.slack = parallel_ ? parallel_slack_.direction() : slack_(max_u, max_v);
    r.origin_slack = parallel_ ? parallel_slack_.origin(max_u, max_v) : 0.0;
    if constexpr (interval_number<B>) {
      enclose(
          B(r.u.lower(), r.u.upper()), B(r.v.lower(), r.v.upper()), r,
          [](double w) { return B(-w, w); }, r.d, r.offset);
    } else {
      using I = typename B::interval_type;
      r.es = input_symbol<B>(0), r.eu = input_symbol<B>(1), r.ev = input_symbol<B>(2);
      std::tie(r.uc, r.ur) = center_radius(r.u.lower(), r.u.upper());
      std::tie(r.vc, r.vr) = center_radius(r.v.lower(), r.v.upper());
      enclose(
          B(r.uc, r.ur, r.eu), B(r.vc, r.vr, r.ev), r, [](double w) { return B(I(-w, w)); }, r.d,
          r.offset);
    }
    return r;
  }

  /// The one formula of a tile's ray directions D (and of parallel rays'
  /// origin offsets), in N: B for the chunks, or IA for its second say. bu
  /// and bv are the tile's u and v in N, margin(w) is [-w, w] in N: a new
  /// one per axis and use (in AA, a symbol of its own), r the slacks.
  template <class N, class Margin>
  void enclose(const N& bu, const N& bv, const tile_directions& r, const Margin& margin, N (&d)[3],
               N (&offset)[3]) const {
    // GCC cannot see that a one-symbol form's loops read its one term only
    // (-Wmaybe-uninitialized on the unset ones); the terms are left unset
    // on purpose, since zeroing N of them per form would cost every op.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
    for (int a = 0; a < 3; ++a) {
      if (parallel_) {
        d[a] = f_[a] + margin(r.slack);
        offset[a] = bu * r_[a] + bv * up_[a] + margin(r.origin_slack);
      } else {
        d[a] = f_[a] + bu * r_[a] + bv * up_[a] + margin(r.slack);
      }
    }
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif
  }

  /// The points of a chunk, E + s D (parallel rays: E + offset + s D), in N.
  template <class N>
  std::array<N, 3> points(const N (&d)[3], const N (&offset)[3], const N& s) const {
    std::array<N, 3> p;
    for (int a = 0; a < 3; ++a)
      p[a] = parallel_ ? eye_[a] + offset[a] + s * d[a] : eye_[a] + s * d[a];
    return p;
  }

  /// Whether the chunk of the tile's rays r over depths [s0, s1] is proven
  /// empty by eval (h, or a tape recording what it decides there); if not,
  /// with AA narrowing, [s0, s1] narrows to the parallelogram's depths.
  template <class Eval>
  chunk exclude_or_narrow(const tile_directions& r, double& s0, double& s1, const Eval& eval) {
    if constexpr (interval_number<B>)
      return exclude_in_ia(r, s0, s1, eval);
    else
      return exclude_or_narrow_in_aa(r, s0, s1, eval);
  }

  /// IA: one inclusion over the chunk's hull, cut to the box the rays
  /// search (the chunk outside it is not theirs).
  template <class Eval>
  chunk exclude_in_ia(const tile_directions& r, double s0, double s1, const Eval& eval) const {
    std::array<B, 3> p = points(r.d, r.offset, B(s0, s1));
    for (int a = 0; a < 3; ++a) {
      if (clip_) p[a] = intersect(p[a], B(clip_->lo[a], clip_->hi[a]));
      if (p[a].is_empty()) return chunk::empty;
    }
    return contains(eval(p[0], p[1], p[2]), 0.0) ? chunk::maybe : chunk::empty;
  }

  /// AA: one form over the chunk, in e_s, e_u and e_v; with narrowing, the
  /// paper's parallelogram in e_s narrows [s0, s1], and the form is kept
  /// (last_) for the pixels' own narrowing (pixel_band).
  template <class Eval>
  chunk exclude_or_narrow_in_aa(const tile_directions& r, double& s0, double& s1,
                                const Eval& eval) {
    const auto [sc, sr] = center_radius(s0, s1);
    const std::array<B, 3> p = points(r.d, r.offset, B(sc, sr, r.es));
    const unsigned clips = domain_clips;
    const B f = eval(p[0], p[1], p[2]);
    const bool unclipped = domain_clips == clips;
    const auto range = to_interval(f);
    last_.valid = false;
    if (!contains(range, 0.0)) return chunk::empty;
    if (!range.is_bounded()) {
      using P = interval<double, typename B::rounding_type>;
      const auto ia = [&] {
        P d[3], offset[3];
        enclose(
            P(r.u.lower(), r.u.upper()), P(r.v.lower(), r.v.upper()), r,
            [](double w) { return P(-w, w); }, d, offset);
        const std::array<P, 3> q = points(d, offset, P(s0, s1));
        return eval(q[0], q[1], q[2]);
      };
      return second_say_excludes(ia) ? chunk::empty : chunk::maybe;
    }
    if (narrowing_) {
      double lo = s0, hi = s1;
      if (!narrow(f, r.es, lo, hi)) return chunk::empty;
      // The whole chunk's form, for the pixels' own narrowing.
      last_ = {f, {r.es, r.eu, r.ev}, s0, s1, sc, sr, r.uc, r.ur, r.vc, r.vr, true, unclipped};
      s0 = lo;
      s1 = hi;
    }
    return chunk::maybe;
  }

  const H& h_;
  glm::dvec3 eye_, f_, r_, up_;
  bool parallel_;
  direction_slack slack_;
  parallel_slack parallel_slack_;
  const double* u_;
  const double* v_;
  const box* clip_;
  bool narrowing_;
  beam_settings settings_;
  tile_tapes* tapes_;
  pixel_tile top_{};
  std::span<beam_ray> rays_;
  std::size_t evaluations_ = 0;
  chunk_form<B> last_;
  pixel_band<B> band_;
};

} // namespace rangecast::detail
