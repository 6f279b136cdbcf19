// rangecast/expression.hpp: an equation h(x, y, z) given as text at run time,
// compiled once to a tape that every number type of the library evaluates.
//
//     const expression h = parse("4(x^2 + y^2) - (1 + z)(1 - z)^3");
//     double v = h(0.1, 0.2, 0.3);                     // a point
//     interval<> r = h(ix, iy, iz);                    // an enclosure
//     frame f = render<reduced_affine<>>(h, scene);    // like a lambda
//
// Grammar, loosest first; binary operators associate to the left but for ^:
//   sum      := product (('+' | '-') product)*
//   product  := unary (('*' | '/') unary | power)*      the second: implicit multiplication
//   unary    := ('-' | '+') unary | power               so -x^2 is -(x^2)
//   power    := primary ('^' unary)?                    so 2^3^2 is 2^9
//   primary  := number | x | y | z | pi | e | '(' sum ')'
//             | sqr sqrt exp log sin cos abs '(' sum ')'
//             | min max '(' sum (',' sum)+ ')' | pow '(' sum ',' sum ')'
// Numbers are decimal or scientific (2, .5, 5., 1.5e-3, 2E+3). A number's
// exponent is read as C reads it, an e or E followed by digits or by a sign
// and digits; any other e after a number is the constant e, a factor: 2e-3x
// is 0.002x, 2e-x is 2e - x, 2e is 2*e. Names are whole words (2ex is the
// unknown name 'ex': write 2e x), so that a misspelt exp is not e*x. The
// exponent of ^ (and pow's second argument) must be a constant integer.
// Implicit multiplication takes a factor that starts with a name or '('
// (4x^2, 2(x + y), (x + 1)(x - 1), x^2y^2, and xyz, a run of the variables'
// letters, is x*y*z); a number as the right factor needs an explicit '*'.
// Right after a division a factor is taken only if the division is a numeric
// fraction, a number literal over a number literal that starts a product
// (the first may carry the term's sign): it is the factor's coefficient, as
// printed equations write them, so 9/4 y^2, 1/2x, 9/4(y + 1) and -9/80 z are
// (9/4)*y^2, (1/2)*x, (9/4)*(y + 1) and (-9/80)*z. After any other division
// (x/2y, pi/2x, 1/2^3x, 9/-4y, 9/4/2y, 2*1/2x, 9/4 y/2x) a factor is refused
// as ambiguous: which of x/(2y) and (x/2)y is meant, the text does not say.
// Anything else throws parse_error, a std::invalid_argument whose message
// names the problem and its 1-based column, counted in bytes.
//
// The tape (tape.hpp, which also shrinks it per region): SSA instructions
// (operation, operands, constant), run by one loop over a slot array of the
// number type, so one piece of code serves double, interval, affine and
// dual. Built while parsing:
// - constants are doubles: a literal is the nearest double to its text, and
//   an operation on constants only is computed once, in double, as a
//   compiler folds 2.0 / 3.0; nothing is reassociated (x - 1 - 0.25 stays
//   two subtractions), since that would change the rounding;
// - a repeated subexpression (the same operation on the same operands, as
//   written: x*y and y*x differ) is computed once, at its first occurrence;
// - x^2 is sqr(x) (the tight square of IA and AA), x^n is pow(x, n), and an
//   operation with one constant operand is the mixed one (x*4 is X * double).
// So the tape computes exactly what the equation written as a C++ lambda with
// double literals computes, with each subexpression it repeats held in a
// local variable, evaluated in the order the equation is read.
// Evaluation allocates nothing while the slots fit in 8 KiB; it is const,
// and safe on many threads.
#pragma once

#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <numbers>
#include <stdexcept>
#include <string>
#include <string_view>
#include <system_error>
#include <type_traits>
#include <unordered_map>
#include <vector>

#include "scalar.hpp"
#include "tape.hpp"

namespace rangecast {

/// What parse() throws for text that is not an equation: the message is the
/// problem, then " at column N" (1-based, in bytes); column() is N.
class parse_error : public std::invalid_argument {
public:
  parse_error(const std::string& problem, std::size_t column)
      : std::invalid_argument(problem + " at column " + std::to_string(column)), column_(column) {}
  std::size_t column() const noexcept { return column_; }

private:
  std::size_t column_;
};

namespace detail {

class equation_parser;

} // namespace detail

/// An equation h(x, y, z), parsed and compiled to a tape: a generic callable
/// on three numbers of one type, as a lambda [](auto x, auto y, auto z) is.
/// Made by parse(); copies are cheap to call and independent.
class expression {
public:
  /// h(x, y, z), computed in X.
  template <tape_number X>
  X operator()(const X& x, const X& y, const X& z) const {
    return tape_(x, y, z);
  }

  /// The instructions one evaluation runs (after folding and sharing).
  std::size_t operations() const noexcept { return tape_.operations(); }
  /// The numbers one evaluation holds at once, the inputs included.
  std::size_t slots() const noexcept { return tape_.slots(); }
  /// The compiled tape: what the renderer shrinks per region.
  const rangecast::tape& as_tape() const noexcept { return tape_; }

  /// An equation parse() turns into this same tape: the operations as
  /// written, each shared one spelled out again, with explicit '*', folded
  /// constants in shortest round-trip form and only the parentheses the
  /// grammar needs. parse(to_string(e)) evaluates exactly as e does.
  friend std::string to_string(const expression& e);

private:
  friend class detail::equation_parser;
  expression(std::vector<detail::tape_node> nodes, std::uint32_t root);

  std::vector<detail::tape_node> nodes_; // SSA: x, y, z, then each value once
  std::uint32_t root_;
  rangecast::tape tape_;
};

/// Parses an equation in x, y and z (grammar above). Throws parse_error (a
/// std::invalid_argument) naming the problem and its column.
inline expression parse(std::string_view equation);

// ---- implementation ----

namespace detail {

/// The arity and operation of each function name.
struct tape_function {
  std::string_view name;
  tape_op op;
  int arguments; ///< exactly this many; min and max: at least 2
};
inline constexpr tape_function tape_functions[] = {
    {"sqr", tape_op::sqr, 1}, {"sqrt", tape_op::sqrt, 1}, {"exp", tape_op::exp, 1},
    {"log", tape_op::log, 1}, {"sin", tape_op::sin, 1},   {"cos", tape_op::cos, 1},
    {"abs", tape_op::abs, 1}, {"min", tape_op::min, 2},   {"max", tape_op::max, 2},
    {"pow", tape_op::pow, 2},
};

inline std::string_view name_of(tape_op op) {
  for (const tape_function& f : tape_functions)
    if (f.op == op) return f.name;
  return "?";
}

/// The parts one after another: the error messages (written with +,
/// GCC 12 warns of an overlap that cannot happen).
template <class... Parts>
std::string concat(const Parts&... parts) {
  std::string s;
  ((s += parts), ...);
  return s;
}

/// The shortest text that reads back as exactly c (std::to_chars).
inline std::string shortest(double c) {
  char text[32];
  const auto [end, ec] = std::to_chars(text, text + sizeof text, c);
  return std::string(text, ec == std::errc{} ? end : text);
}

/// Reads an equation into SSA nodes: a recursive descent over the grammar
/// at the top of this file, with constant folding and common subexpressions
/// shared as each operation is made.
class equation_parser {
public:
  explicit equation_parser(std::string_view text) : text_(text) {
    for (int v = 0; v < 3; ++v)
      nodes_.push_back({tape_op::variable, 0, 0, v, 0.0});
  }

  expression parse() {
    // Node indices are 32 bits; an equation makes fewer nodes than bytes.
    if (text_.size() > max_length)
      throw parse_error(concat("an equation longer than ", std::to_string(max_length), " bytes"),
                        1);
    advance();
    value v = sum();
    if (token_.kind == token_kind::close) throw parse_error("unbalanced ')'", column(token_));
    if (token_.kind == token_kind::comma) throw parse_error("unexpected ','", column(token_));
    return expression(std::move(nodes_), as_node(v));
  }

private:
  static constexpr std::size_t max_length = std::size_t(1) << 28;
  static constexpr int max_depth = 200;

  enum class token_kind {
    end,
    number,
    constant, ///< pi or e
    variable,
    function,
    plus,
    minus,
    times,
    divide,
    caret,
    open,
    close,
    comma
  };
  struct token {
    token_kind kind = token_kind::end;
    std::size_t begin = 0, end = 0; ///< the text, as byte offsets
    double number = 0;              ///< a number's value, or pi's or e's
    int variable = 0;
    const tape_function* function = nullptr;
  };
  /// How a value was written, for the numeric fractions of product(): a
  /// number literal, one behind unary signs (-9), or anything else (9^2,
  /// (9), 2*3, pi, x).
  enum class spelling : std::uint8_t { other, literal, signed_literal };
  /// A parsed operand: a constant, or a node. [begin, end) is its text.
  struct value {
    bool is_constant;
    double c;
    std::uint32_t node;
    std::size_t begin, end;
    spelling written = spelling::other;
  };

  static std::size_t column(const token& t) { return t.begin + 1; }
  std::string_view text_of(const token& t) const { return text_.substr(t.begin, t.end - t.begin); }
  std::string quoted(const token& t) const { return concat("'", text_of(t), "'"); }

  // ---- lexing ----

  static bool is_letter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  }
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  /// Reads the next token into token_, keeping the last one in previous_.
  void advance() {
    previous_ = token_;
    std::size_t p = token_.end;
    while (p < text_.size() && is_space(text_[p]))
      ++p;
    token_ = token{};
    token_.begin = p;
    if (p == text_.size()) {
      token_.end = p;
      return;
    }
    if (p < variables_end_) return variable(p); // inside a run such as xyz
    const char c = text_[p];
    if (is_digit(c) || (c == '.' && p + 1 < text_.size() && is_digit(text_[p + 1])))
      return number(p);
    if (is_letter(c)) return name(p);
    static constexpr std::string_view symbols = "+-*/^(),";
    static constexpr token_kind kinds[] = {token_kind::plus,   token_kind::minus, token_kind::times,
                                           token_kind::divide, token_kind::caret, token_kind::open,
                                           token_kind::close,  token_kind::comma};
    const std::size_t k = symbols.find(c);
    if (k == std::string_view::npos) {
      const auto byte = static_cast<unsigned char>(c);
      if (byte >= 0x20 && byte < 0x7f)
        throw parse_error(concat("unexpected character '", c, "'"), p + 1);
      static constexpr char hex[] = "0123456789abcdef";
      throw parse_error(concat("unexpected byte 0x", hex[byte >> 4], hex[byte & 15]), p + 1);
    }
    token_.kind = kinds[k];
    token_.end = p + 1;
  }

  /// digits [. digits] [(e | E) [+-] digits], or . digits [...]; an e not
  /// followed by digits, signed or not, is the constant e (2e-x is 2*e - x).
  void number(std::size_t p) {
    std::size_t q = p;
    while (q < text_.size() && is_digit(text_[q]))
      ++q;
    if (q < text_.size() && text_[q] == '.') {
      ++q;
      while (q < text_.size() && is_digit(text_[q]))
        ++q;
    }
    if (q < text_.size() && (text_[q] == 'e' || text_[q] == 'E')) {
      std::size_t r = q + 1;
      if (r < text_.size() && (text_[r] == '+' || text_[r] == '-')) ++r;
      if (r < text_.size() && is_digit(text_[r])) {
        while (r < text_.size() && is_digit(text_[r]))
          ++r;
        q = r;
      }
    }
    token_.kind = token_kind::number;
    token_.end = q;
    const auto [end, ec] = std::from_chars(text_.data() + p, text_.data() + q, token_.number);
    if (ec != std::errc{} || end != text_.data() + q || !std::isfinite(token_.number))
      throw parse_error(concat("number ", quoted(token_), " is out of range"), column(token_));
  }

  /// A variable, a constant or a function; a run of x, y and z is read one
  /// letter at a time (xyz is x*y*z).
  void name(std::size_t p) {
    std::size_t q = p;
    while (q < text_.size() && (is_letter(text_[q]) || is_digit(text_[q])))
      ++q;
    const std::string_view word = text_.substr(p, q - p);
    token_.end = q;
    for (const tape_function& f : tape_functions) {
      if (f.name == word) {
        token_.kind = token_kind::function;
        token_.function = &f;
        return;
      }
    }
    if (word == "pi" || word == "e") {
      token_.kind = token_kind::constant;
      token_.number = word == "pi" ? std::numbers::pi : std::numbers::e;
      return;
    }
    if (word.find_first_not_of("xyz") == std::string_view::npos) {
      variables_end_ = q;
      return variable(p);
    }
    std::size_t after = q;
    while (after < text_.size() && is_space(text_[after]))
      ++after;
    if (after < text_.size() && text_[after] == '(')
      throw parse_error(concat("unknown function ", quoted(token_)), column(token_));
    throw parse_error(concat("unknown name ", quoted(token_), " (the variables are x, y and z)"),
                      column(token_));
  }

  void variable(std::size_t p) {
    token_.kind = token_kind::variable;
    token_.variable = text_[p] - 'x';
    token_.end = p + 1;
  }

  // ---- the grammar ----

  /// Counts nesting, so that no input can exhaust the stack.
  struct nesting {
    explicit nesting(equation_parser& p) : p(p) {
      if (++p.depth_ > max_depth)
        throw parse_error(concat("nesting deeper than ", std::to_string(max_depth), " levels"),
                          column(p.token_));
    }
    ~nesting() { --p.depth_; }
    nesting(const nesting&) = delete;
    nesting& operator=(const nesting&) = delete;
    equation_parser& p;
  };

  static bool starts_factor(token_kind k) {
    return k == token_kind::constant || k == token_kind::variable || k == token_kind::function ||
           k == token_kind::open;
  }

  value sum() {
    value v = product();
    while (token_.kind == token_kind::plus || token_.kind == token_kind::minus) {
      const token op = token_;
      advance();
      const value w = product();
      v = binary(op.kind == token_kind::plus ? tape_op::add : tape_op::sub, v, w);
    }
    return v;
  }

  value product() {
    value v = unary();
    bool after_ambiguous_division = false; // one no factor may follow
    for (;;) {
      if (token_.kind == token_kind::times || token_.kind == token_kind::divide) {
        const bool divide = token_.kind == token_kind::divide;
        advance();
        const value w = unary();
        // A numeric fraction (9/4, -9/80) is a coefficient: a factor may
        // follow it. v is still as written only if it is the product's
        // first operand (binary() makes every result spelling::other).
        const bool numeric_fraction =
            divide && v.written != spelling::other && w.written == spelling::literal;
        v = binary(divide ? tape_op::div : tape_op::mul, v, w);
        after_ambiguous_division = divide && !numeric_fraction;
      } else if (starts_factor(token_.kind)) {
        // Implicit multiplication.
        if (after_ambiguous_division)
          throw parse_error("a factor right after a division is ambiguous (write a/(b*c) or "
                            "a/b*c)",
                            column(token_));
        const value w = power();
        v = binary(tape_op::mul, v, w);
      } else if (token_.kind == token_kind::number) {
        throw parse_error(concat("expected an operator before ", quoted(token_)), column(token_));
      } else {
        return v;
      }
    }
  }

  value unary() {
    if (token_.kind != token_kind::minus && token_.kind != token_kind::plus) return power();
    const token op = token_;
    const nesting guard(*this);
    advance();
    value v = unary();
    const spelling written =
        v.written == spelling::other ? spelling::other : spelling::signed_literal;
    if (op.kind == token_kind::minus) v = apply(tape_op::neg, v, 0, op.begin, v.end);
    v.begin = op.begin;
    v.written = written;
    return v;
  }

  value power() {
    value base = primary();
    if (token_.kind != token_kind::caret) return base;
    const token caret = token_;
    const nesting guard(*this);
    advance();
    const value e = unary();
    const bool base_is_e = text_.substr(base.begin, base.end - base.begin) == "e";
    return raise(base, e, "'^'", column(caret), base_is_e ? " (for e^x write exp(x))" : "",
                 base.begin, e.end);
  }

  value primary() {
    const token t = token_;
    switch (t.kind) {
    case token_kind::number:
      advance();
      return {true, t.number, 0, t.begin, t.end, spelling::literal};
    case token_kind::constant:
      advance();
      return {true, t.number, 0, t.begin, t.end};
    case token_kind::variable:
      advance();
      return {false, 0.0, std::uint32_t(t.variable), t.begin, t.end};
    case token_kind::open: {
      const nesting guard(*this);
      advance();
      value v = sum();
      close(t);
      v.begin = t.begin;
      v.end = previous_.end;
      v.written = spelling::other; // (9)/4 x is no numeric fraction
      return v;
    }
    case token_kind::function:
      return call(t);
    default:
      break;
    }
    if (previous_.end > 0) // after an operator, '(' or ','
      throw parse_error(concat("expected an expression after ", quoted(previous_)),
                        column(previous_));
    if (t.kind == token_kind::close) throw parse_error("unbalanced ')'", column(t));
    throw parse_error("expected an expression", column(t));
  }

  /// Consumes the ')' that closes `open`.
  void close(const token& open) {
    if (token_.kind != token_kind::close) throw parse_error("unbalanced '('", column(open));
    advance();
  }

  value call(const token& name) {
    const tape_function& f = *name.function;
    advance();
    if (token_.kind != token_kind::open)
      throw parse_error(concat("expected '(' after ", quoted(name)), column(name));
    const token open = token_;
    const nesting guard(*this);
    advance();
    std::vector<value> args{sum()};
    while (token_.kind == token_kind::comma) {
      advance();
      args.push_back(sum());
    }
    close(open);
    const int count = int(args.size());
    const bool variadic = f.op == tape_op::min || f.op == tape_op::max;
    if (variadic ? count < f.arguments : count != f.arguments)
      throw parse_error(concat(quoted(name), " takes ", std::to_string(f.arguments),
                               variadic           ? " or more arguments"
                               : f.arguments == 1 ? " argument"
                                                  : " arguments",
                               ", not ", std::to_string(count)),
                        column(name));
    const std::size_t end = previous_.end;
    if (f.op == tape_op::pow)
      return raise(args[0], args[1], quoted(name), column(name), "", name.begin, end);
    if (f.arguments == 1) return apply(f.op, args[0], 0, name.begin, end);
    value v = args[0];
    for (std::size_t k = 1; k < args.size(); ++k)
      v = binary(f.op, v, args[k]);
    v.begin = name.begin;
    v.end = end;
    return v;
  }

  // ---- making values: folding, sharing ----

  /// base^e for a constant integer e: sqr for 2, pow otherwise. The text
  /// [begin, end) is the power's.
  value raise(const value& base, const value& e, const std::string& what, std::size_t at,
              const char* hint, std::size_t begin, std::size_t end) {
    if (!e.is_constant)
      throw parse_error(concat("the exponent of ", what, " must be a constant integer", hint), at);
    if (e.c != std::trunc(e.c))
      throw parse_error(concat("the exponent ", shortest(e.c), " of ", what, " is not an integer"),
                        at);
    if (!(std::abs(e.c) <= double(std::numeric_limits<int>::max())))
      throw parse_error(concat("the exponent ", shortest(e.c), " of ", what, " is out of range"),
                        at);
    const int n = int(e.c);
    return n == 2 ? apply(tape_op::sqr, base, 0, begin, end)
                  : apply(tape_op::pow, base, n, begin, end);
  }

  /// A unary operation (pow with exponent n) whose text is [begin, end).
  value apply(tape_op op, const value& a, int n, std::size_t begin, std::size_t end) {
    if (a.is_constant) return folded(fold(op, a.c, 0.0, n), begin, end);
    return {false, 0.0, node({op, a.node, 0, n, 0.0}), begin, end};
  }

  /// A binary operation, its mixed form if one operand is a constant.
  value binary(tape_op op, const value& a, const value& b) {
    if (a.is_constant && b.is_constant) return folded(fold(op, a.c, b.c, 0), a.begin, b.end);
    tape_node n{op, a.node, b.node, 0, 0.0};
    if (op == tape_op::min || op == tape_op::max) {
      if (a.is_constant) n.a = node({tape_op::constant, 0, 0, 0, a.c});
      if (b.is_constant) n.b = node({tape_op::constant, 0, 0, 0, b.c});
    } else if (a.is_constant || b.is_constant) {
      const bool left = a.is_constant;
      n = {mixed(op, left), left ? b.node : a.node, 0, 0, left ? a.c : b.c};
    }
    return {false, 0.0, node(n), a.begin, b.end};
  }

  /// The operation with constant c on the left (or right) of a value.
  static tape_op mixed(tape_op op, bool constant_left) {
    switch (op) {
    case tape_op::add:
      return tape_op::add_c;
    case tape_op::sub:
      return constant_left ? tape_op::rsub_c : tape_op::sub_c;
    case tape_op::mul:
      return tape_op::mul_c;
    default:
      return constant_left ? tape_op::rdiv_c : tape_op::div_c;
    }
  }

  /// op on constants, in double, as the same operation on double literals.
  static double fold(tape_op op, double a, double b, int n) {
    switch (op) {
    case tape_op::add:
      return a + b;
    case tape_op::sub:
      return a - b;
    case tape_op::mul:
      return a * b;
    case tape_op::div:
      return a / b;
    case tape_op::neg:
      return -a;
    case tape_op::sqr:
      return rangecast::sqr(a);
    case tape_op::pow:
      return rangecast::pow(a, n);
    case tape_op::sqrt:
      return rangecast::sqrt(a);
    case tape_op::exp:
      return rangecast::exp(a);
    case tape_op::log:
      return rangecast::log(a);
    case tape_op::sin:
      return rangecast::sin(a);
    case tape_op::cos:
      return rangecast::cos(a);
    case tape_op::abs:
      return rangecast::abs(a);
    case tape_op::min:
      return rangecast::min(a, b);
    case tape_op::max:
      return rangecast::max(a, b);
    default:
      return a; // the other operations never have constant operands only
    }
  }

  /// A folded constant, the text [begin, end); refused if it is not finite
  /// (1/0, log(0), 2^2000), which no number type could hold as a constant.
  value folded(double c, std::size_t begin, std::size_t end) const {
    if (!std::isfinite(c))
      throw parse_error(concat("'", text_.substr(begin, end - begin), "' is ",
                               std::isnan(c) ? "not a number" : "not finite"),
                        begin + 1);
    return {true, c, 0, begin, end};
  }

  /// A value as a node: constants get one of their own (an equation that is
  /// a constant).
  std::uint32_t as_node(const value& v) {
    return v.is_constant ? node({tape_op::constant, 0, 0, 0, v.c}) : v.node;
  }

  /// The node for n: an existing one if the same operation on the same
  /// operands (and constant, by its bits) was made before.
  std::uint32_t node(const tape_node& n) {
    const key k{n.op, n.a, n.b, n.n, std::bit_cast<std::uint64_t>(n.c)};
    const auto [it, inserted] = shared_.try_emplace(k, std::uint32_t(nodes_.size()));
    if (inserted) nodes_.push_back(n);
    return it->second;
  }

  struct key {
    tape_op op;
    std::uint32_t a, b;
    int n;
    std::uint64_t c;
    bool operator==(const key&) const = default;
  };
  struct key_hash {
    std::size_t operator()(const key& k) const noexcept {
      std::uint64_t h = std::uint64_t(k.op) * 0x9e3779b97f4a7c15ull;
      for (const std::uint64_t w :
           {std::uint64_t(k.a), std::uint64_t(k.b), std::uint64_t(unsigned(k.n)), k.c})
        h = (h ^ w) * 0xbf58476d1ce4e5b9ull + (h >> 29);
      return std::size_t(h);
    }
  };

  std::string_view text_;
  token token_, previous_;
  std::size_t variables_end_ = 0; ///< the end of the last run of x, y and z read
  int depth_ = 0;
  std::vector<tape_node> nodes_;
  std::unordered_map<key, std::uint32_t, key_hash> shared_;
};

} // namespace detail

inline expression::expression(std::vector<detail::tape_node> nodes, std::uint32_t root)
    : nodes_(std::move(nodes)), root_(root), tape_(nodes_, root_) {}

inline expression parse(std::string_view equation) {
  return detail::equation_parser(equation).parse();
}

/// Writes the tree below the root with an explicit stack (a long sum is a
/// deep tree), each operand in parentheses only where the grammar needs
/// them to read back the same tree.
inline std::string to_string(const expression& e) {
  using detail::tape_op;
  // Precedence: 1 sums, 2 products, 3 unary minus (and negative constants),
  // 4 powers, 5 atoms.
  const auto level = [&](const detail::tape_node& n) {
    switch (n.op) {
    case tape_op::add:
    case tape_op::sub:
    case tape_op::add_c:
    case tape_op::sub_c:
    case tape_op::rsub_c:
      return 1;
    case tape_op::mul:
    case tape_op::div:
    case tape_op::mul_c:
    case tape_op::div_c:
    case tape_op::rdiv_c:
      return 2;
    case tape_op::neg:
      return 3;
    case tape_op::constant:
      return std::signbit(n.c) ? 3 : 5;
    case tape_op::sqr:
    case tape_op::pow:
      return 4;
    default:
      return 5;
    }
  };
  // What is left to write, last first: text, a number, or a node that needs
  // precedence `least` to go without parentheses. On the right of a binary
  // operator a minus sign is parenthesized too (x - (-y), 4*(-x)).
  struct task {
    enum { write_text, write_number, write_node } what;
    std::string_view text;
    double c;
    std::uint32_t node;
    int least;
    bool right;
  };
  std::vector<task> stack;
  const auto text = [&](std::string_view s) {
    stack.push_back({task::write_text, s, 0, 0, 0, false});
  };
  const auto number = [&](double c, bool right) {
    stack.push_back({task::write_number, {}, c, 0, 0, right});
  };
  const auto operand = [&](std::uint32_t i, int least, bool right) {
    stack.push_back({task::write_node, {}, 0, i, least, right});
  };
  std::string out;
  operand(e.root_, 1, false);
  while (!stack.empty()) {
    const task t = stack.back();
    stack.pop_back();
    if (t.what == task::write_text) {
      out += t.text;
      continue;
    }
    if (t.what == task::write_number) {
      const bool parens = t.right && std::signbit(t.c);
      out += parens ? detail::concat("(", detail::shortest(t.c), ")") : detail::shortest(t.c);
      continue;
    }
    const detail::tape_node& n = e.nodes_[t.node];
    const int l = level(n);
    if (l < t.least || (t.right && l == 3)) {
      text(")");
      operand(t.node, 1, false);
      text("(");
      continue;
    }
    switch (n.op) {
    case tape_op::variable:
      out += char('x' + n.n);
      break;
    case tape_op::constant:
      out += detail::shortest(n.c);
      break;
    case tape_op::add:
    case tape_op::sub:
    case tape_op::mul:
    case tape_op::div: {
      static constexpr std::string_view signs[] = {" + ", " - ", "*", "/"};
      operand(n.b, l + 1, true);
      text(signs[int(n.op) - int(tape_op::add)]);
      operand(n.a, l, false);
      break;
    }
    case tape_op::add_c:
    case tape_op::sub_c:
      number(n.c, true);
      text(n.op == tape_op::add_c ? " + " : " - ");
      operand(n.a, 1, false);
      break;
    case tape_op::rsub_c:
      operand(n.a, 2, true);
      text(" - ");
      number(n.c, false);
      break;
    case tape_op::mul_c:
    case tape_op::rdiv_c:
      operand(n.a, 3, true);
      text(n.op == tape_op::mul_c ? "*" : "/");
      number(n.c, false);
      break;
    case tape_op::div_c:
      number(n.c, true);
      text("/");
      operand(n.a, 2, false);
      break;
    case tape_op::neg:
      operand(n.a, 4, false);
      text("-");
      break;
    case tape_op::sqr:
    case tape_op::pow:
      number(n.op == tape_op::sqr ? 2 : n.n, false);
      text("^");
      operand(n.a, 5, false);
      break;
    default: // the functions
      text(")");
      if (detail::is_binary(n.op)) {
        operand(n.b, 1, false);
        text(", ");
      }
      operand(n.a, 1, false);
      text("(");
      text(detail::name_of(n.op));
      break;
    }
  }
  return out;
}

} // namespace rangecast
