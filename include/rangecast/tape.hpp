// rangecast/tape.hpp: the compiled form of an equation, and tapes that
// shrink per region.
//
// A tape is SSA instructions (operation, operands, constant) run by one loop
// over a slot array of the number type, so one piece of code serves double,
// interval, affine and dual; expression.hpp makes one from text. Evaluated
// over a region in an inclusion type, a tape can record, for each min and
// max, which side won outright there (its range wholly below, or above, the
// other's); shrink() then gives the tape h is on that region: each decided
// min or max replaced by its winner and every instruction only the losers
// read dropped, its slots numbered anew. Its sub-regions (the pieces a root
// search splits off) run the short tape and may shrink it further, so that
// a union of many balls runs, near a ray's root, the few balls close to it.
// The idea is Fidget's and libfive's, for voxel tiles; here it goes along
// rays and through beams (raycast.hpp).
//
// What a shrunk tape computes: on its region, the same real function as its
// parent (a decided min(a, b) is a there); a number type's enclosure of it
// may be tighter than the parent's (the winner's own, where the parent's
// min of two overlapping enclosures, in a sub-region, or AA's linearized
// min, would be wider), never looser, so a search may take another path
// to the same roots. A min or max is decided only where the loser is
// defined on the whole region (no sqrt or log of a possibly negative
// number, no division by a possibly zero one below it): where it is not,
// h itself is undefined, and the short tape must not define it.
#pragma once

#include <array>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <span>
#include <type_traits>
#include <vector>

#include "packet.hpp"
#include "scalar.hpp"

namespace rangecast {

namespace detail {

/// The scalar a tape's constants are made in for X (innermost_scalar_t).
template <class X>
using tape_scalar_t = innermost_scalar_t<X>;

} // namespace detail

/// A number type a tape runs on: the shared API, and constants made from its
/// scalar. double, float, interval, affine and dual of those all are.
template <class X>
concept tape_number = std::copyable<X> &&
    requires(const X& a, const X& b, detail::tape_scalar_t<X> c, int n) {
  X(c);
  { a + b } -> std::convertible_to<X>;
  { a - b } -> std::convertible_to<X>;
  { (a * b) } -> std::convertible_to<X>;
  { a / b } -> std::convertible_to<X>;
  { a + c } -> std::convertible_to<X>;
  { a - c } -> std::convertible_to<X>;
  { c - a } -> std::convertible_to<X>;
  { (c * a) } -> std::convertible_to<X>;
  { a / c } -> std::convertible_to<X>;
  { c / a } -> std::convertible_to<X>;
  { -a } -> std::convertible_to<X>;
  { sqr(a) } -> std::convertible_to<X>;
  { pow(a, n) } -> std::convertible_to<X>;
  { sqrt(a) } -> std::convertible_to<X>;
  { exp(a) } -> std::convertible_to<X>;
  { log(a) } -> std::convertible_to<X>;
  { sin(a) } -> std::convertible_to<X>;
  { cos(a) } -> std::convertible_to<X>;
  { abs(a) } -> std::convertible_to<X>;
  { min(a, b) } -> std::convertible_to<X>;
  { max(a, b) } -> std::convertible_to<X>;
};

namespace detail {

/// The operations of a tape. a and b are operands, c a constant, n an integer.
enum class tape_op : std::uint8_t {
  variable, ///< x, y or z (n = 0, 1, 2): an input, never executed
  constant, ///< c as a number (min and max take their constants so)
  add,      ///< a + b
  sub,      ///< a - b
  mul,      ///< a * b
  div,      ///< a / b
  add_c,    ///< a + c
  sub_c,    ///< a - c
  rsub_c,   ///< c - a
  mul_c,    ///< c * a
  div_c,    ///< a / c
  rdiv_c,   ///< c / a
  neg,      ///< -a
  sqr,      ///< a^2
  pow,      ///< a^n
  sqrt,
  exp,
  log,
  sin,
  cos,
  abs,
  min, ///< min(a, b)
  max, ///< max(a, b)
};

/// One SSA value: an operation on earlier values (by index).
struct tape_node {
  tape_op op;
  std::uint32_t a = 0, b = 0;
  int n = 0;
  double c = 0;
};

/// One step of the compiled tape: operands and result are slots.
struct tape_instruction {
  tape_op op;
  /// Defined wherever its operands are, whatever their enclosures say: the
  /// operand of sqrt or log, a divisor, is of a sign that holds by the
  /// tape's construction (sqrt of a sum of squares).
  bool total = false;
  std::uint32_t out, a, b;
  int n;
  double c;
};

/// A tape's slots for one evaluation: on the stack while they fit in 8 KiB,
/// else on the heap. Only the slots the tape uses are constructed, and not
/// even those where X needs no constructor to live (trivially copyable and
/// destructible, as double, interval and packets of them are: the buffer
/// holds such objects from its start, C++20's implicit object creation):
/// every slot is written before it is read, and a packet's default
/// constructor zeroes all its lanes, a third of a packet<double, 16>
/// evaluation of a short tape. (Not std::uninitialized_default_construct_n:
/// <memory> brings <ostream>.)
template <class X>
class tape_slots {
public:
  static constexpr std::size_t inline_capacity = 8192 / sizeof(X);
  static constexpr bool unconstructed = std::is_trivially_copy_constructible_v<X> &&
                                        std::is_trivially_copy_assignable_v<X> &&
                                        std::is_trivially_destructible_v<X>;

  explicit tape_slots(std::size_t n) : n_(n) {
    if (n <= inline_capacity) {
      if constexpr (!unconstructed)
        for (std::size_t k = 0; k < n; ++k)
          ::new (static_cast<void*>(buffer_.data() + k * sizeof(X))) X;
      data_ = std::launder(reinterpret_cast<X*>(buffer_.data()));
    } else {
      heap_.resize(n);
      data_ = heap_.data();
    }
  }
  ~tape_slots() {
    if constexpr (!unconstructed)
      if (heap_.empty())
        for (std::size_t k = 0; k < n_; ++k)
          data_[k].~X();
  }
  tape_slots(const tape_slots&) = delete;
  tape_slots& operator=(const tape_slots&) = delete;

  X& operator[](std::uint32_t i) noexcept { return data_[i]; }

private:
  alignas(X) std::array<unsigned char, inline_capacity * sizeof(X)> buffer_;
  std::vector<X> heap_;
  std::size_t n_;
  X* data_;
};

/// Whether an operation reads b.
constexpr bool is_binary(tape_op op) noexcept {
  return op == tape_op::add || op == tape_op::sub || op == tape_op::mul || op == tape_op::div ||
         op == tape_op::min || op == tape_op::max;
}

/// What an evaluation over a region proved of one min or max: that its
/// left (a) or right (b) operand is the result everywhere there, or neither.
enum class tape_choice : std::uint8_t { both, left, right };

/// What a recording evaluation writes: a choice per min and max, in tape
/// order, and per slot whether its value may be undefined somewhere in the
/// region. Kept by the caller, so that recording allocates nothing once
/// the buffers have grown.
struct tape_record {
  std::vector<tape_choice> choices;
  std::vector<std::uint8_t> partial;
  std::size_t decided = 0; ///< choices that are not both
};

/// The buffers shrink() works in, kept by the caller for the same reason.
struct tape_scratch {
  std::vector<std::uint32_t> alias, renamed, last_use, slot, free;
  std::vector<std::uint8_t> sign;
};

/// What the tape's construction alone says of a value's sign, for every x,
/// y and z: nothing, >= 0 or > 0 (in the reals: rounding is the
/// enclosures' business, not this).
inline constexpr std::uint8_t any_sign = 0, non_negative = 1, positive = 2;

inline std::uint8_t sign_of(const tape_node& node, std::uint8_t a, std::uint8_t b) {
  const auto at_least = [](std::uint8_t x, std::uint8_t y) { return std::uint8_t(x < y ? x : y); };
  switch (node.op) {
  case tape_op::constant:
    return node.c > 0 ? positive : node.c == 0 ? non_negative : any_sign;
  case tape_op::sqr:
  case tape_op::abs:
  case tape_op::sqrt:
    return a == positive ? positive : non_negative;
  case tape_op::exp:
    return positive;
  case tape_op::pow:
    if (node.n == 0) return positive;
    return node.n % 2 == 0 ? (a == positive ? positive : non_negative) : a;
  case tape_op::add:
    return a != any_sign && b != any_sign ? std::max(a, b) : any_sign;
  case tape_op::mul:
  case tape_op::min:
    return at_least(a, b);
  case tape_op::max:
    return std::max(a, b);
  case tape_op::add_c:
    return a == any_sign || node.c < 0 ? any_sign : node.c > 0 ? positive : a;
  case tape_op::mul_c:
  case tape_op::div_c:
    return node.c > 0 ? a : node.c == 0 && node.op == tape_op::mul_c ? non_negative : any_sign;
  case tape_op::div:
    return b == positive ? a : any_sign;
  case tape_op::rdiv_c:
    return node.c > 0 && a == positive ? positive : any_sign;
  default:
    return any_sign;
  }
}

/// Whether node is defined wherever its operands are, by their sign classes.
inline bool is_total(const tape_node& node, std::uint8_t a, std::uint8_t b) {
  switch (node.op) {
  case tape_op::sqrt:
    return a != any_sign;
  case tape_op::log:
  case tape_op::rdiv_c:
    return a == positive;
  case tape_op::pow:
    return node.n >= 0 || a == positive;
  case tape_op::div:
    return b == positive;
  default:
    return true;
  }
}

} // namespace detail

/// A compiled tape h(x, y, z): callable on three numbers of one type, as a
/// lambda [](auto x, auto y, auto z) is. Evaluation allocates nothing while
/// the slots fit in 8 KiB (Table 1 needs at most 8; a slot is one number);
/// it is const, and safe on many threads.
class tape {
public:
  tape() = default;
  /// From SSA nodes: x, y and z (variables 0, 1, 2) first, every node's
  /// operands before it; the tape computes `root` and what it reads.
  tape(std::span<const detail::tape_node> nodes, std::uint32_t root) {
    detail::tape_scratch scratch;
    assign(nodes, root, scratch);
  }

  /// h(x, y, z), computed in X.
  template <tape_number X>
  X operator()(const X& x, const X& y, const X& z) const {
    return run<false>(x, y, z, nullptr);
  }

  /// h over a region, in an inclusion type X, recording into `record`
  /// which side of each min and max won there (see shrink).
  template <tape_number X>
  X operator()(const X& x, const X& y, const X& z, detail::tape_record& record) const {
    record.choices.assign(choices_, detail::tape_choice::both);
    record.partial.assign(slot_count_, 0);
    record.decided = 0;
    return run<true>(x, y, z, &record);
  }

  /// The instructions one evaluation runs.
  std::size_t operations() const noexcept { return code_.size(); }
  /// The numbers one evaluation holds at once, the inputs included.
  std::size_t slots() const noexcept { return slot_count_; }
  /// The min and max instructions: what a recording evaluation decides.
  std::size_t choices() const noexcept { return choices_; }
  /// The sin and cos instructions.
  std::size_t trigonometric() const noexcept { return trigonometric_; }

  /// Makes `out` this tape on the region `record` was recorded on: each
  /// decided min or max replaced by its winner, each instruction that only
  /// losers read dropped, the slots allocated anew. `out` keeps its
  /// buffers, so that shrinking allocates nothing once they have grown.
  void shrink(const detail::tape_record& record, tape& out, detail::tape_scratch& scratch) const;

private:
  template <bool Record, class X>
  X run(const X& x, const X& y, const X& z, detail::tape_record* record) const;

  /// Compiles `nodes` (each operand v read as alias[v], if alias is given).
  void assign(std::span<const detail::tape_node> nodes, std::uint32_t root,
              detail::tape_scratch& scratch, const std::uint32_t* alias = nullptr);

  std::vector<detail::tape_node> ssa_; // inputs 0, 1, 2, then one node per instruction
  std::vector<detail::tape_instruction> code_;
  std::uint32_t root_ = 0; // in ssa_
  std::uint32_t slot_count_ = 3, result_slot_ = 0, choices_ = 0, trigonometric_ = 0;
};

namespace detail {

/// The tapes one root search at a time runs on its pieces: level k >= 1 is
/// a tape shrunk k times, from the tape the search started with (level 0)
/// down to the piece being searched. Kept per thread and reused.
struct tape_pieces {
  std::vector<tape> tapes;
  tape_record record;
  tape_scratch scratch;
  bool shrink = true;           ///< false: the searches run the tape they are given
  std::size_t instructions = 0; ///< run by every evaluation through these pieces
};

} // namespace detail

/// A tape by reference, callable as the tape is: what the renderer hands
/// its searches, so that a shrunk tape costs no copy. With `pieces` set, a
/// root search along a ray shrinks it further per piece (along_ray).
struct tape_ref {
  const tape* code;                      ///< the tape called
  detail::tape_pieces* pieces = nullptr; ///< also counts the instructions run
  /// The tape on (x, y, z), counted in pieces.
  template <tape_number X>
  X operator()(const X& x, const X& y, const X& z) const {
    if (pieces) pieces->instructions += code->operations();
    return (*code)(x, y, z);
  }
};

/// A surface that carries a tape the renderer may shrink (expression does).
template <class H>
concept tape_surface = requires(const H& h) {
  { h.as_tape() } -> std::same_as<const tape&>;
};

// ---- implementation ----

namespace detail {

/// Whether v may be undefined somewhere: empty, as sqrt and log of negative
/// numbers and division by zero are.
template <class X>
bool may_be_undefined(const X& v) {
  return to_interval(v).is_empty();
}

/// Whether op's result may be undefined somewhere in the region, where its
/// operands are defined: a domain that their enclosures may leave.
template <class X>
bool may_leave_domain(const tape_instruction& i, const X& a, const X& b) {
  if (i.total) return false;
  switch (i.op) {
  case tape_op::sqrt:
    return !(to_interval(a).lower() >= 0);
  case tape_op::log:
    return !(to_interval(a).lower() > 0);
  case tape_op::div:
    return contains(to_interval(b), 0.0);
  case tape_op::rdiv_c:
    return contains(to_interval(a), 0.0);
  case tape_op::div_c:
    return i.c == 0;
  case tape_op::pow:
    return i.n < 0 && contains(to_interval(a), 0.0);
  default:
    return false;
  }
}

} // namespace detail

namespace detail {

/// What instruction i decides on its operands (a, and s[i.b]), for
/// tape::run's recording: whether its value may be undefined somewhere on
/// the region, and for a min or max, which operand wins there (the next of
/// record's choices). Before i's output slot is written: it may be the
/// slot of a dead operand's.
template <class X, class Slots>
RANGECAST_INLINE void record_instruction(const tape_instruction& i, const X& a, Slots& s,
                                         tape_record& record, std::size_t& choice) {
  const bool binary = is_binary(i.op), reads = i.op != tape_op::constant;
  const bool pa = reads && record.partial[i.a], pb = binary && record.partial[i.b];
  bool partial = pa || pb || (reads && may_leave_domain(i, a, s[i.b]));
  if (i.op == tape_op::min || i.op == tape_op::max) {
    const X& b = s[i.b];
    const bool a_wins = i.op == tape_op::min ? certainly_le(a, b) : certainly_ge(a, b);
    const bool b_wins = i.op == tape_op::min ? certainly_le(b, a) : certainly_ge(b, a);
    tape_choice& c = record.choices[choice++];
    // The loser must be defined on the whole region: else so is not h.
    if (a_wins && !pb) {
      c = tape_choice::left;
      partial = pa;
    } else if (b_wins && !pa) {
      c = tape_choice::right;
      partial = pb;
    }
    record.decided += c != tape_choice::both;
  }
  record.partial[i.out] = partial;
}

/// How many lanes each_lane computes before it stores them, as measured on
/// Table 1's tapes: a double's in blocks of 128 bytes (8 SSE registers),
/// which the compiler vectorizes without proving that out is no operand;
/// an interval's or affine form's one at a time (staged, they ran up to
/// 1.6x slower); any other's (dual) all N at once, as a packet's own
/// operations do (one at a time, 1.2x slower).
template <class V, std::size_t N>
consteval std::size_t lane_block() {
  if constexpr (std::is_arithmetic_v<V>)
    return 128 / sizeof(V) < N ? 128 / sizeof(V) : N;
  else if constexpr (requires { typename V::rounding_type; })
    return 1;
  else
    return N;
}

/// Lane k of out as lane(k), for every k, into out's slot: not through a
/// packet returned and copied.
template <std::size_t N, class V, class F>
RANGECAST_INLINE void each_lane(V* out, F lane) {
  constexpr std::size_t block = lane_block<V, N>();
  for (std::size_t k0 = 0; k0 < N; k0 += block) {
    V r[block];
    for (std::size_t k = 0; k < block && k0 + k < N; ++k)
      r[k] = lane(k0 + k);
    for (std::size_t k = 0; k < block && k0 + k < N; ++k)
      out[k0 + k] = r[k];
  }
}

/// The scalar pow's squarings (scalar.hpp) on all lanes at once, into out:
/// its products but two, 1 times the first power it takes (exact) and the
/// square after the last (read by none). Each test is outside the lane
/// loops, so that no lane computes both sides of it (1 / x for every n).
template <std::size_t N, class V>
RANGECAST_INLINE void power_lanes(V* out, const V* a, int n) {
  unsigned m = n < 0 ? 0u - unsigned(n) : unsigned(n);
  if (m == 0) {
    for (std::size_t k = 0; k < N; ++k)
      out[k] = V(1);
    return;
  }
  V base[N], result[N];
  for (std::size_t k = 0; k < N; ++k)
    base[k] = a[k];
  for (; !(m & 1); m >>= 1)
    for (std::size_t k = 0; k < N; ++k)
      base[k] *= base[k];
  for (std::size_t k = 0; k < N; ++k)
    result[k] = base[k];
  for (m >>= 1; m != 0; m >>= 1) {
    for (std::size_t k = 0; k < N; ++k)
      base[k] *= base[k];
    if (m & 1)
      for (std::size_t k = 0; k < N; ++k)
        result[k] *= base[k];
  }
  if (n < 0)
    for (std::size_t k = 0; k < N; ++k)
      out[k] = V(1) / result[k];
  else
    for (std::size_t k = 0; k < N; ++k)
      out[k] = result[k];
}

/// One instruction on one number, by the operands its operation has (the
/// slot of b, the constant c and n fetched only by the operations that read
/// them): tape::run's step on anything but a packet.
template <class X, class Slots>
struct scalar_step {
  using S = tape_scalar_t<X>;
  static constexpr bool on_packets = false;
  const tape_instruction& i;
  X& out;
  const X& a;
  Slots& s;

  RANGECAST_INLINE void constant() const { out = X(S(i.c)); }
  template <class F>
  RANGECAST_INLINE void unary(F f) const {
    out = f(a);
  }
  template <class F>
  RANGECAST_INLINE void binary(F f) const {
    out = f(a, s[i.b]);
  }
  template <class F>
  RANGECAST_INLINE void with_c(F f) const {
    out = f(a, S(i.c));
  }
  RANGECAST_INLINE void power() const { out = pow(a, i.n); }
};

/// The same on packets: every lane as one V alone runs it, computed into
/// out's slot (each_lane), and a double's pow by the packet's own squarings.
template <class V, std::size_t N, class Slots>
struct lane_step {
  using S = tape_scalar_t<V>;
  static constexpr bool on_packets = true;
  const tape_instruction& i;
  V* out;
  const V* a;
  Slots& s;

  lane_step(const tape_instruction& i, packet<V, N>& out, const packet<V, N>& a, Slots& s)
      : i(i), out(&out[0]), a(&a[0]), s(s) {}
  RANGECAST_INLINE void constant() const {
    const V c(S(i.c));
    for (std::size_t k = 0; k < N; ++k)
      out[k] = c;
  }
  template <class F>
  RANGECAST_INLINE void unary(F f) const {
    each_lane<N>(out, [&](std::size_t k) { return f(a[k]); });
  }
  template <class F>
  RANGECAST_INLINE void binary(F f) const {
    const V* const b = &s[i.b][0];
    each_lane<N>(out, [&](std::size_t k) { return f(a[k], b[k]); });
  }
  template <class F>
  RANGECAST_INLINE void with_c(F f) const {
    const S c = S(i.c);
    unary([&](const V& u) { return f(u, c); });
  }
  RANGECAST_INLINE void power() const {
    if constexpr (std::floating_point<V>)
      power_lanes<N>(out, a, i.n);
    else
      unary([n = i.n](const V& u) { return pow(u, n); });
  }
};

template <class X, class Slots>
struct step_for {
  using type = scalar_step<X, Slots>;
};
template <class V, std::size_t N, class Slots>
struct step_for<packet<V, N>, Slots> {
  using type = lane_step<V, N, Slots>;
};

/// Past every tape_op's case: where the compiler can be told so, the
/// dispatch of each instruction then has no bound check (measured: without
/// it, a reduced form's batched torus ran 1.3x slower, by GCC's layout).
[[noreturn]] inline void no_other_op() noexcept {
#if defined(__GNUC__)
  __builtin_unreachable();
#elif defined(_MSC_VER)
  __assume(0);
#endif
}

/// Instruction i on its operands (a, and s[i.b]), into out: one step of
/// tape::run, on numbers or packets of them (step_for).
template <class X, class Slots>
RANGECAST_INLINE void execute(const tape_instruction& i, X& out, const X& a, Slots& s) {
  using Step = typename step_for<X, Slots>::type;
  const Step l{i, out, a, s};
  switch (i.op) {
  case tape_op::variable:
    break;
  case tape_op::constant:
    l.constant();
    break;
  case tape_op::add:
    l.binary([](const auto& u, const auto& v) { return u + v; });
    break;
  case tape_op::sub:
    l.binary([](const auto& u, const auto& v) { return u - v; });
    break;
  case tape_op::mul:
    l.binary([](const auto& u, const auto& v) { return u * v; });
    break;
  case tape_op::div:
    l.binary([](const auto& u, const auto& v) { return u / v; });
    break;
  case tape_op::add_c:
    l.with_c([](const auto& u, auto c) { return u + c; });
    break;
  case tape_op::sub_c:
    l.with_c([](const auto& u, auto c) { return u - c; });
    break;
  case tape_op::rsub_c:
    l.with_c([](const auto& u, auto c) { return c - u; });
    break;
  case tape_op::mul_c:
    l.with_c([](const auto& u, auto c) { return c * u; });
    break;
  case tape_op::div_c:
    l.with_c([](const auto& u, auto c) { return u / c; });
    break;
  case tape_op::rdiv_c:
    l.with_c([](const auto& u, auto c) { return c / u; });
    break;
  case tape_op::neg:
    l.unary([](const auto& u) { return -u; });
    break;
  case tape_op::sqr:
    l.unary([](const auto& u) { return sqr(u); });
    break;
  case tape_op::pow:
    l.power();
    break;
  case tape_op::sqrt:
    l.unary([](const auto& u) { return sqrt(u); });
    break;
  case tape_op::exp:
    l.unary([](const auto& u) { return exp(u); });
    break;
  case tape_op::log:
    l.unary([](const auto& u) { return log(u); });
    break;
  case tape_op::sin:
    l.unary([](const auto& u) { return sin(u); });
    break;
  case tape_op::cos:
    l.unary([](const auto& u) { return cos(u); });
    break;
  case tape_op::abs:
    l.unary([](const auto& u) { return abs(u); });
    break;
  case tape_op::min:
    l.binary([](const auto& u, const auto& v) { return min(u, v); });
    break;
  case tape_op::max:
    l.binary([](const auto& u, const auto& v) { return max(u, v); });
    break;
  default:
    // Past every tape_op. On packets the compiler is told so, and the
    // dispatch has no bound check; on one number, the check measured faster
    // kept (7% on an interval's torus, against every case returning).
    if constexpr (Step::on_packets) no_other_op();
  }
}

} // namespace detail

template <bool Record, class X>
X tape::run(const X& x, const X& y, const X& z, detail::tape_record* record) const {
  detail::tape_slots<X> s(slot_count_);
  s[0] = x;
  s[1] = y;
  s[2] = z;
  [[maybe_unused]] std::size_t choice = 0;
  if constexpr (Record)
    for (std::uint32_t v = 0; v < 3; ++v)
      record->partial[v] = detail::may_be_undefined(s[v]);
  for (const detail::tape_instruction& i : code_) {
    X& out = s[i.out]; // never an operand's slot
    const X& a = s[i.a];
    if constexpr (Record) detail::record_instruction(i, a, s, *record, choice);
    detail::execute(i, out, a, s);
  }
  return s[result_slot_];
}

/// Compiles SSA nodes to slots: each value gets a slot from the free ones,
/// and gives it back after its last use, so the tape needs as many slots as
/// values are alive at once. A result never shares a slot with its
/// operands. Only what the root reads is compiled. Two passes, since every
/// shrink runs this on the whole parent tape: a walk from the end finds
/// each value's last reader (and so what the root reads at all), and one
/// forward pass renumbers, classifies signs, allocates slots and emits.
inline void tape::assign(std::span<const detail::tape_node> nodes, std::uint32_t root,
                         detail::tape_scratch& scratch, const std::uint32_t* alias) {
  using detail::tape_op;
  const std::uint32_t n = std::uint32_t(nodes.size());
  constexpr std::uint32_t unread = 0, never = std::numeric_limits<std::uint32_t>::max();
  const auto read = [alias](std::uint32_t v) { return alias ? alias[v] : v; };
  root = read(root);
  // Each value's last reader among the nodes the root reads (unread: none;
  // never: the root itself, which must keep its slot). Operands come
  // first, so walking from the end meets every live reader of a value
  // before the value, and its last reader first.
  std::vector<std::uint32_t>& last_use = scratch.last_use;
  last_use.assign(n, unread);
  last_use[root] = never;
  for (std::uint32_t i = n; i-- > 3;) {
    const detail::tape_node& node = nodes[i];
    if (last_use[i] == unread || node.op == tape_op::constant) continue;
    if (const std::uint32_t a = read(node.a); last_use[a] == unread) last_use[a] = i;
    if (detail::is_binary(node.op))
      if (const std::uint32_t b = read(node.b); last_use[b] == unread) last_use[b] = i;
  }
  // The live nodes, renumbered (inputs stay 0, 1, 2), with their slots.
  std::vector<std::uint32_t>& renamed = scratch.renamed;
  std::vector<std::uint32_t>& slot = scratch.slot;
  std::vector<std::uint32_t>& free = scratch.free;
  std::vector<std::uint8_t>& sign = scratch.sign;
  renamed.resize(n);
  slot.resize(n);
  sign.resize(n);
  free.clear();
  ssa_.clear();
  code_.clear();
  choices_ = trigonometric_ = 0;
  slot_count_ = 3;
  for (std::uint32_t v = 0; v < 3; ++v) {
    renamed[v] = slot[v] = v;
    sign[v] = detail::any_sign;
    ssa_.push_back(nodes[v]);
    if (last_use[v] == unread) free.push_back(v); // an unused input
  }
  for (std::uint32_t i = 3; i < n; ++i) {
    if (last_use[i] == unread) continue;
    detail::tape_node node = nodes[i];
    const bool reads = node.op != tape_op::constant, binary = detail::is_binary(node.op);
    const std::uint32_t a = reads ? read(node.a) : 0, b = binary ? read(node.b) : 0;
    const std::uint8_t sa = reads ? sign[a] : detail::any_sign,
                       sb = binary ? sign[b] : detail::any_sign;
    sign[i] = detail::sign_of(node, sa, sb);
    if (free.empty()) {
      slot[i] = slot_count_++;
    } else {
      slot[i] = free.back();
      free.pop_back();
    }
    code_.push_back({node.op, detail::is_total(node, sa, sb), slot[i], reads ? slot[a] : 0,
                     binary ? slot[b] : 0, node.n, node.c});
    choices_ += node.op == tape_op::min || node.op == tape_op::max;
    trigonometric_ += node.op == tape_op::sin || node.op == tape_op::cos;
    if (reads && last_use[a] == i) free.push_back(slot[a]);
    if (binary && b != a && last_use[b] == i) free.push_back(slot[b]);
    if (reads) node.a = renamed[a];
    if (binary) node.b = renamed[b];
    renamed[i] = std::uint32_t(ssa_.size());
    ssa_.push_back(node);
  }
  root_ = renamed[root];
  result_slot_ = slot[root];
}

inline void tape::shrink(const detail::tape_record& record, tape& out,
                         detail::tape_scratch& scratch) const {
  using detail::tape_choice;
  using detail::tape_op;
  // Each value's stand-in: itself, or a decided min's or max's winner's.
  const std::uint32_t n = std::uint32_t(ssa_.size());
  std::vector<std::uint32_t>& alias = scratch.alias;
  alias.resize(n);
  std::size_t choice = 0;
  for (std::uint32_t i = 0; i < n; ++i) {
    alias[i] = i;
    const detail::tape_node& node = ssa_[i];
    if (i < 3 || (node.op != tape_op::min && node.op != tape_op::max)) continue;
    const tape_choice c = record.choices[choice++];
    if (c == tape_choice::left) alias[i] = alias[node.a];
    if (c == tape_choice::right) alias[i] = alias[node.b];
  }
  // The nodes with every operand read through its stand-in: assign() keeps
  // what the root's stand-in reads.
  out.assign(ssa_, root_, scratch, alias.data());
}

} // namespace rangecast
