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
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <span>

#include <glm/glm.hpp>

#include "../affine.hpp"
#include "../interval.hpp"
#include "../reduced_affine.hpp"
#include "../roots.hpp"
#include "../scene.hpp"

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

/// A rectangle of pixels [i0, i1) x [j0, j1).
struct pixel_tile {
  int i0, j0, i1, j1;
  int width() const noexcept { return i1 - i0; }
  int height() const noexcept { return j1 - j0; }
};

/// One pixel's ray as the tile pass sees it.
struct beam_ray {
  glm::dvec3 dir{0.0};           ///< the unit direction, as the per-ray search uses it
  double t0 = 0, t1 = -1;        ///< its search domain; t0 > t1: none (it misses the box)
  interval<double> forward{1.0}; ///< dir . F, enclosed: depth s = t (dir . F)
  double front = 0;              ///< every depth s below this is proven empty
  double reach = 0;              ///< the end of the last chunk not proven empty
  double shared = 0;             ///< tile evaluations shared out to this pixel
  std::uint8_t level = 0;        ///< 1 + the level of the tile whose front it got
  bool active() const noexcept { return t0 <= t1; }
  /// The ray parameter t from which its own search must start.
  double start() const noexcept {
    return std::max(t0, (interval<double>(front) / forward).lower());
  }
  /// Where its own search should look first: the surface the tile could not
  /// exclude lies before this (unless the front stopped at the budget).
  double first_piece_end() const noexcept {
    return std::clamp((interval<double>(reach) / forward).upper(), start(), t1);
  }
};

/// How a tile's front advances and when tiles stop splitting, chosen by
/// measurement on the Table 1 surfaces (bench/beams; see raycast.hpp).
struct beam_settings {
  int top = 16;     ///< the side of the tiles the image is cut into
  int smallest = 2; ///< tiles at most this wide stop splitting and hand over
  /// A tile stalls (and splits) when its depth step falls below this many
  /// times its width across the rays: the inclusion is then dominated by
  /// the width, and only a narrower tile can do better.
  double stall = 0.5;
  std::size_t budget = 48; ///< inclusions per tile at most, before it hands over
};

/// The tile pass of one top-level tile: B is the number type of the chunk
/// inclusions, H the surface.
template <class B, class H>
class beam_pass {
public:
  /// `geometry` gives the chunks' frame (E, F, R, U and each pixel's u, v);
  /// `clip` the box chunks are cut to (IA only; null for the paper's [0, T]).
  beam_pass(const H& h, const glm::dvec3& eye, const glm::dvec3& forward, const glm::dvec3& right,
            const glm::dvec3& up, const double* u, const double* v, const box* clip, bool narrowing,
            const beam_settings& settings)
      : h_(h), eye_(eye), f_(forward), r_(right), up_(up), u_(u), v_(v), clip_(clip),
        narrowing_(narrowing), settings_(settings) {}

  /// Runs the pass over the pixels of `top`, whose rays are `rays` (row-major
  /// within top), setting each ray's front, level and shared cost. Returns
  /// the number of chunk inclusions evaluated.
  std::size_t run(const pixel_tile& top, std::span<beam_ray> rays) {
    top_ = top;
    rays_ = rays;
    evaluations_ = 0;
    descend(top, 0.0, -1, 1);
    return evaluations_;
  }

private:
  enum class chunk { empty, maybe };

  beam_ray& ray(int i, int j) const {
    return rays_[std::size_t(j - top_.j0) * std::size_t(top_.width()) + std::size_t(i - top_.i0)];
  }

  /// The depths the tile's rays search, [s_a, s_b]; false if none does.
  bool depth_range(const pixel_tile& t, double& s_a, double& s_b, int& active) const {
    using safe = interval<double>;
    s_a = std::numeric_limits<double>::infinity();
    s_b = -s_a;
    active = 0;
    for (int j = t.j0; j < t.j1; ++j)
      for (int i = t.i0; i < t.i1; ++i) {
        const beam_ray& r = ray(i, j);
        if (!r.active()) continue;
        ++active;
        s_a = std::min(s_a, (safe(r.t0) * r.forward).lower());
        s_b = std::max(s_b, (safe(r.t1) * r.forward).upper());
      }
    return active > 0;
  }

  /// The tile's front from `front` on, then its four quarters' (or its
  /// pixels' fronts, once it is small or its rays are all done). `step` is
  /// the depth step the parent stalled at (negative for the top tile).
  void descend(const pixel_tile& t, double front, double step, int level) {
    double s_a, s_b;
    int active;
    if (!depth_range(t, s_a, s_b, active)) return;
    const std::size_t before = evaluations_;
    double reach = s_b;
    const double s = advance(t, std::max(front, s_a), s_b, reach, step);
    const double share = double(evaluations_ - before) / active;
    for (int j = t.j0; j < t.j1; ++j)
      for (int i = t.i0; i < t.i1; ++i) {
        beam_ray& r = ray(i, j);
        r.shared += share;
        r.front = s;
        r.reach = reach;
        r.level = std::uint8_t(level);
      }
    if (s >= s_b || (t.width() <= settings_.smallest && t.height() <= settings_.smallest)) return;
    const int im = t.i0 + (t.width() + 1) / 2, jm = t.j0 + (t.height() + 1) / 2;
    for (const pixel_tile q : {pixel_tile{t.i0, t.j0, im, jm}, pixel_tile{im, t.j0, t.i1, jm},
                               pixel_tile{t.i0, jm, im, t.j1}, pixel_tile{im, jm, t.i1, t.j1}})
      if (q.i0 < q.i1 && q.j0 < q.j1) descend(q, s, step, level + 1);
  }

  /// Pushes the proven-empty front from s towards s_end: the step grows
  /// while chunks are excluded and shrinks where they are not, until it is
  /// small against the tile's width there (the tile stalls). `reach` gets
  /// the end of the last chunk that was not excluded, `step` the step it
  /// stalled at (in: the parent's, where a quarter starts: about twice its
  /// own stall step, so that it neither wastes halvings nor overshoots).
  double advance(const pixel_tile& t, double s, double s_end, double& reach, double& step) {
    // The tile's width across its rays per unit depth.
    const double across = std::max(u_[t.i1 - 1] - u_[t.i0], v_[t.j0] - v_[t.j1 - 1]);
    const auto stall_step = [&](double depth) {
      return std::max(settings_.stall * across * depth, 1e-12 * std::abs(s_end));
    };
    if (step < 0) step = std::max(4 * stall_step(s), (s_end - s) / 4);
    step = std::max(step, 2 * stall_step(s));
    for (std::size_t n = 0; s < s_end && n < settings_.budget; ++n) {
      if (step < stall_step(s)) break;
      double lo = s;
      const double hi = std::min(s + step, s_end);
      ++evaluations_;
      if (test(t, lo, hi) == chunk::empty) {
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

  /// Whether the chunk of t over depths [s0, s1] is proven empty; with AA
  /// narrowing, s0 rises to where the parallelogram starts.
  chunk test(const pixel_tile& t, double& s0, double s1) const {
    using safe = interval<double>;
    const safe s(s0, s1), u(u_[t.i0], u_[t.i1 - 1]), v(v_[t.j1 - 1], v_[t.j0]);
    // The pixels' unit directions, divided by their forward parts, lie within
    // a few ulps of F + u R + v U: rounding in forming and normalizing them.
    const double slack = 64 * std::numeric_limits<double>::epsilon() *
                         (1 + std::max(std::abs(u.lower()), std::abs(u.upper())) +
                          std::max(std::abs(v.lower()), std::abs(v.upper())));
    if constexpr (interval_number<B>) {
      const B bs(s0, s1), bu(u.lower(), u.upper()), bv(v.lower(), v.upper()), margin(-slack, slack);
      B p[3];
      for (int a = 0; a < 3; ++a) {
        p[a] = eye_[a] + bs * (f_[a] + bu * r_[a] + bv * up_[a] + margin);
        // The rays search inside the box only: the chunk outside it is not theirs.
        if (clip_) p[a] = intersect(p[a], B(clip_->lo[a], clip_->hi[a]));
        if (p[a].is_empty()) return chunk::empty;
      }
      return contains(h_(p[0], p[1], p[2]), 0.0) ? chunk::maybe : chunk::empty;
    } else {
      using I = typename B::interval_type;
      const auto es = input_symbol<B>(0), eu = input_symbol<B>(1), ev = input_symbol<B>(2);
      const auto [sc, sr] = center_radius(s0, s1);
      const auto [uc, ur] = center_radius(u.lower(), u.upper());
      const auto [vc, vr] = center_radius(v.lower(), v.upper());
      const B bs(sc, sr, es), bu(uc, ur, eu), bv(vc, vr, ev);
      B p[3];
      for (int a = 0; a < 3; ++a)
        p[a] = eye_[a] + bs * (f_[a] + bu * r_[a] + bv * up_[a] + B(I(-slack, slack)));
      const B f = h_(p[0], p[1], p[2]);
      const I range = to_interval(f);
      if (!contains(range, 0.0)) return chunk::empty;
      if (!range.is_bounded()) {
        // AA turns an overflow anywhere into "entire": IA gets a second say.
        using P = interval<double, typename B::rounding_type>;
        P q[3];
        for (int a = 0; a < 3; ++a)
          q[a] = eye_[a] + P(s0, s1) * (f_[a] + P(u.lower(), u.upper()) * r_[a] +
                                        P(v.lower(), v.upper()) * up_[a] + P(-slack, slack));
        return contains(h_(q[0], q[1], q[2]), 0.0) ? chunk::maybe : chunk::empty;
      }
      if (narrowing_) {
        double lo = s0, hi = s1;
        if (!narrow(f, es, lo, hi)) return chunk::empty;
        s0 = lo;
      }
      return chunk::maybe;
    }
  }

  const H& h_;
  glm::dvec3 eye_, f_, r_, up_;
  const double* u_;
  const double* v_;
  const box* clip_;
  bool narrowing_;
  beam_settings settings_;
  pixel_tile top_{};
  std::span<beam_ray> rays_;
  std::size_t evaluations_ = 0;
};

} // namespace rangecast::detail
