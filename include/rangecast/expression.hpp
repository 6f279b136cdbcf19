// rangecast/expression.hpp: an equation h(x, y, z) given as text at run time,
// compiled once to a tape that every number type of the library evaluates.
//
//     const expression h = parse("4(x^2 + y^2) - (1 + z)(1 - z)^3");
//     double v = h(0.1, 0.2, 0.3);                     // a point
//     interval<> r = h(ix, iy, iz);                    // an enclosure
//     frame f = render<reduced_affine<>>(h, scene);    // like a lambda
//     const expression m = parse_vm(text);              // Fidget's .vm format
//
// Grammar, loosest first; binary operators associate to the left but for ^:
//   model    := (name '=' sum end)* sum end?            definitions, then h
//   end      := ';' | a line break outside parentheses (see below)
//   sum      := product (('+' | '-') product)*
//   product  := unary (('*' | '/') unary | power)*      the second: implicit multiplication
//   unary    := ('-' | '+') unary | power               so -x^2 is -(x^2)
//   power    := primary ('^' unary)?                    so 2^3^2 is 2^9
//   primary  := number | x | y | z | pi | e | name | '(' sum ')'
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
// A model is a DAG written as text: `name = sum` defines a name for its
// value, computed once, which the statements after it use as a factor
// (r = x^2 + y^2; max(r + z^2 - 1, 0.25 - r)); the last statement is h. A
// name is a word of letters, digits and '_' that is no function, not pi or
// e, and not a run of x, y and z (those are products); it is defined once,
// before its use. Statements end at ';' or at a line break, unless the
// break is inside parentheses, or the line ends with an operator, or the
// next line starts with one (+ - * / ^): a long sum may break before or
// after its signs, while a factor on the next line is never multiplied in.
// '#' starts a comment, to the end of the line. Nesting takes no stack (the
// parser's own is on the heap) up to 100,000 levels; text is at most 16 MiB.
// Anything else throws parse_error, a std::invalid_argument whose message
// names the problem and its 1-based column, counted in bytes, and its line
// if the text has several.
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
#include <optional>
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

/// What parse() and parse_vm() throw for text that is not a model: the
/// message is the problem, then " at column N" (1-based, in bytes) for text
/// of one line, " at line L, column N" for text of several.
class parse_error : public std::invalid_argument {
public:
  /// The problem at a column of text of one line.
  parse_error(const std::string& problem, std::size_t column)
      : std::invalid_argument(problem + " at column " + std::to_string(column)), line_(1),
        column_(column) {}
  /// The problem at a line and column of text of several lines.
  parse_error(const std::string& problem, std::size_t line, std::size_t column)
      : std::invalid_argument(problem + " at line " + std::to_string(line) + ", column " +
                              std::to_string(column)),
        line_(line), column_(column) {}
  std::size_t line() const noexcept { return line_; }     ///< 1-based; 1 for text of one line
  std::size_t column() const noexcept { return column_; } ///< 1-based, in bytes

private:
  std::size_t line_, column_;
};

namespace detail {

class tape_builder;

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
  /// grammar needs. parse(to_string(e)) evaluates exactly as e does. The
  /// text is a tree: a model whose shared parts share parts grows with the
  /// number of paths through it (Fidget's bear.vm: 657 lines, 63 KB).
  friend std::string to_string(const expression& e);

private:
  friend class detail::tape_builder;
  expression(std::vector<detail::tape_node> nodes, std::uint32_t root);

  std::vector<detail::tape_node> nodes_; // SSA: x, y, z, then each value once
  std::uint32_t root_;
  rangecast::tape tape_;
};

/// Parses an equation in x, y and z, with its definitions (grammar above).
/// Throws parse_error (a std::invalid_argument) naming the problem and
/// where it is.
inline expression parse(std::string_view equation);

/// Parses a model in Fidget's .vm format: one SSA operation a line, `id op
/// operands...`, the last line's value being h; lines that start with '#'
/// and blank lines are skipped, and an id may be any word (a later line with
/// the same id replaces it, as in Fidget). The operations are those of
/// Fidget's and MPR's published models: var-x var-y var-z, const (a number),
/// add sub mul div min max, neg square sqrt abs exp ln sin cos; Fidget's
/// others (tan, atan2, floor, mod, ...) are refused as unsupported. The same
/// tape as parse() makes: folded, shared, square as sqr. Throws parse_error
/// with the line and column of the problem.
inline expression parse_vm(std::string_view text);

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

/// A byte offset in text as its 1-based line and column (in bytes).
struct text_position {
  std::size_t line, column;
};
inline text_position position_of(std::string_view text, std::size_t offset) {
  text_position p{1, offset + 1};
  for (std::size_t k = 0; k < offset; ++k) {
    if (text[k] == '\n') {
      ++p.line;
      p.column = offset - k;
    }
  }
  return p;
}

/// The SSA nodes of a tape as its text is read, with constants folded and
/// repeated operations shared as each one is made: what both syntaxes
/// (parse, parse_vm) and record() (record.hpp) build their expressions with.
class tape_builder {
protected:
  /// Node indices are 32 bits, and memory grows with the text (a flat sum
  /// x + x + ... of 16 MiB takes 1 GB, the worst case measured): 16 MiB
  /// holds 100 times Fidget's largest model.
  static constexpr std::size_t max_length = std::size_t(1) << 24;

  /// Errors in text with lines (`say_line`) give line and column, else the
  /// column only.
  tape_builder(std::string_view text, bool say_line) : text_(text), say_line_(say_line) {
    for (int v = 0; v < 3; ++v)
      nodes_.push_back({tape_op::variable, 0, 0, v, 0.0});
  }

  /// How a value was written, for the numeric fractions of the equation
  /// syntax: a number literal, one behind unary signs (-9), or anything else
  /// (9^2, (9), 2*3, pi, x, a name).
  enum class spelling : std::uint8_t { other, literal, signed_literal };
  /// A value read: a constant, or a node. [begin, end) is its text.
  struct value {
    bool is_constant;
    double c;
    std::uint32_t node;
    std::size_t begin, end;
    spelling written = spelling::other;
  };

  /// The error `problem` at byte `offset` of the text.
  parse_error error(const std::string& problem, std::size_t offset) const {
    const text_position p = position_of(text_, offset);
    return say_line_ ? parse_error(problem, p.line, p.column) : parse_error(problem, p.column);
  }
  /// The error for byte p of the text, which nothing reads: quoted if it is
  /// printable ASCII, else in hex (a message holds no control bytes).
  parse_error unexpected(std::size_t p) const {
    const char c = text_[p];
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x20 && byte < 0x7f) return error(concat("unexpected character '", c, "'"), p);
    static constexpr char hex[] = "0123456789abcdef";
    return error(concat("unexpected byte 0x", hex[byte >> 4], hex[byte & 15]), p);
  }

  /// Where byte `offset` is, as an error says it.
  std::string where(std::size_t offset) const {
    const text_position p = position_of(text_, offset);
    return say_line_
               ? concat("line ", std::to_string(p.line), ", column ", std::to_string(p.column))
               : concat("column ", std::to_string(p.column));
  }

  /// The offset of the line break at or after p, or the text's end.
  std::size_t end_of_line(std::size_t p) const {
    const std::size_t q = text_.find('\n', p);
    return q == std::string_view::npos ? text_.size() : q;
  }

  void check_length(const char* what) const {
    if (text_.size() > max_length)
      throw error(concat(what, " longer than ", std::to_string(max_length >> 20), " MiB"), 0);
  }

  /// The expression whose value is v.
  expression finish(const value& v) {
    const std::uint32_t root = as_node(v); // before nodes_ is moved from (Clang moves first)
    return expression(std::move(nodes_), root);
  }

  /// A unary operation (pow with exponent n) whose text is [begin, end).
  value apply(tape_op op, const value& a, int n, std::size_t begin, std::size_t end) {
    if (a.is_constant) return folded(fold(op, a.c, 0.0, n), begin, end);
    return {false, 0.0, node({op, a.node, 0, n, 0.0}), begin, end};
  }

  /// A binary operation, its mixed form if one operand is a constant; its
  /// text runs from a's beginning to b's end.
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

  /// A folded constant, the text [begin, end); refused if it is not finite
  /// (1/0, log(0), 2^2000), which no number type could hold as a constant.
  value folded(double c, std::size_t begin, std::size_t end) const {
    if (!std::isfinite(c))
      throw error(concat("'", text_.substr(begin, end - begin), "' is ",
                         std::isnan(c) ? "not a number" : "not finite"),
                  begin);
    return {true, c, 0, begin, end};
  }

  std::string_view text_;

private:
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

protected: // record.hpp folds with it too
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

private:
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

  bool say_line_;
  std::vector<tape_node> nodes_;
  std::unordered_map<key, std::uint32_t, key_hash> shared_;
};

/// Reads an equation, with its definitions, into SSA nodes: the grammar at
/// the top of this file, parsed top-down with an explicit stack of the
/// rules under way (a model nests as deep as its memory allows, not as its
/// thread's stack does).
class equation_parser : tape_builder {
public:
  explicit equation_parser(std::string_view text)
      : tape_builder(text, text.find('\n') != std::string_view::npos) {}

  expression parse() {
    check_length("an equation");
    advance();
    for (;;) {
      while (token_.kind == token_kind::semicolon)
        advance();
      if (token_.kind == token_kind::end && !names_.empty())
        throw error("expected the equation after the definitions", token_.begin);
      if (defines()) {
        definition();
        continue;
      }
      const token first = token_;
      const value h = sum();
      end_statement();
      while (token_.kind == token_kind::semicolon)
        advance();
      if (token_.kind == token_kind::end) return finish(h);
      throw error("only the last statement is the equation: the others define names (r = ...)",
                  first.begin);
    }
  }

private:
  /// Far deeper than any model (Fidget's prospero.vm is 677 levels deep as
  /// a tree), and a bound on memory for hostile text: a level holds at most
  /// four frames of the parser's stack.
  static constexpr int max_depth = 100000;

  enum class token_kind {
    end,
    number,
    constant, ///< pi or e
    variable,
    function,
    name, ///< any other word: a definition's name
    plus,
    minus,
    times,
    divide,
    caret,
    open,
    close,
    comma,
    semicolon,
    assign
  };
  struct token {
    token_kind kind = token_kind::end;
    std::size_t begin = 0, end = 0; ///< the text, as byte offsets
    double number = 0;              ///< a number's value, or pi's or e's
    int variable = 0;
    const tape_function* function = nullptr;
    bool new_line = false; ///< a line break outside parentheses before it
  };

  std::string_view text_of(const token& t) const { return text_.substr(t.begin, t.end - t.begin); }
  std::string quoted(const token& t) const { return concat("'", text_of(t), "'"); }

  // ---- lexing ----

  static bool is_letter(char c) {
    return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_';
  }
  static bool is_digit(char c) { return c >= '0' && c <= '9'; }
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

  /// The end of the word (letters and digits) that starts at p.
  std::size_t word_end(std::size_t p) const {
    while (p < text_.size() && (is_letter(text_[p]) || is_digit(text_[p])))
      ++p;
    return p;
  }

  /// Reads the next token into token_, keeping the last one in previous_.
  /// Spaces, line breaks and comments (# to the end of the line) separate
  /// tokens.
  void advance() {
    previous_ = token_;
    std::size_t p = token_.end;
    bool new_line = false;
    while (p < text_.size()) {
      if (text_[p] == '#') {
        p = end_of_line(p);
      } else if (is_space(text_[p])) {
        new_line = new_line || text_[p] == '\n';
        ++p;
      } else {
        break;
      }
    }
    token_ = token{};
    token_.begin = p;
    token_.new_line = new_line && open_parentheses_ == 0;
    if (p == text_.size()) {
      token_.end = p;
      return;
    }
    if (p < variables_end_) return variable(p); // inside a run such as xyz
    const char c = text_[p];
    if (is_digit(c) || (c == '.' && p + 1 < text_.size() && is_digit(text_[p + 1])))
      return number(p);
    if (is_letter(c)) return name(p);
    static constexpr std::string_view symbols = "+-*/^(),;=";
    static constexpr token_kind kinds[] = {
        token_kind::plus,      token_kind::minus, token_kind::times, token_kind::divide,
        token_kind::caret,     token_kind::open,  token_kind::close, token_kind::comma,
        token_kind::semicolon, token_kind::assign};
    const std::size_t k = symbols.find(c);
    if (k == std::string_view::npos) throw unexpected(p);
    token_.kind = kinds[k];
    token_.end = p + 1;
    if (token_.kind == token_kind::open) ++open_parentheses_;
    if (token_.kind == token_kind::close && open_parentheses_ > 0) --open_parentheses_;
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
      throw error(concat("number ", quoted(token_), " is out of range"), token_.begin);
  }

  /// A variable, a constant, a function or a name; a run of x, y and z is
  /// read one letter at a time (xyz is x*y*z).
  void name(std::size_t p) {
    const std::size_t q = word_end(p);
    const std::string_view word = text_.substr(p, q - p);
    token_.end = q;
    token_.kind = token_kind::name;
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
    } else if (word.find_first_not_of("xyz") == std::string_view::npos) {
      variables_end_ = q;
      variable(p);
    }
  }

  void variable(std::size_t p) {
    token_.kind = token_kind::variable;
    token_.variable = text_[p] - 'x';
    token_.end = p + 1;
  }

  // ---- statements ----

  /// Whether the statement at token_ is a definition: a word, then '='.
  bool defines() const {
    const token_kind k = token_.kind;
    if (k != token_kind::name && k != token_kind::variable && k != token_kind::constant &&
        k != token_kind::function)
      return false;
    std::size_t p = word_end(token_.begin);
    while (p < text_.size() && (text_[p] == ' ' || text_[p] == '\t'))
      ++p;
    return p < text_.size() && text_[p] == '=';
  }

  /// name = sum
  void definition() {
    const token name = token_;
    const std::string_view word = text_.substr(name.begin, word_end(name.begin) - name.begin);
    const std::string quoted_word = concat("'", word, "'");
    if (name.kind == token_kind::variable)
      throw error(concat(quoted_word, " cannot be defined: x, y and z are the variables"),
                  name.begin);
    if (name.kind == token_kind::constant)
      throw error(concat(quoted_word, " cannot be defined: it is a constant"), name.begin);
    if (name.kind == token_kind::function)
      throw error(concat(quoted_word, " cannot be defined: it is a function"), name.begin);
    if (const auto it = names_.find(word); it != names_.end())
      throw error(concat(quoted_word, " is defined already (at ", where(it->second.at), ")"),
                  name.begin);
    advance(); // to '='
    advance();
    defining_ = word;
    const value v = sum();
    end_statement();
    defining_ = {};
    names_.emplace(word, definition_of{v, name.begin});
  }

  /// A statement ends at ';', a line break outside parentheses, or the end.
  void end_statement() const {
    if (token_.kind == token_kind::close) throw error("unbalanced ')'", token_.begin);
    if (token_.kind == token_kind::comma) throw error("unexpected ','", token_.begin);
    if (token_.kind == token_kind::assign)
      throw error("unexpected '=' (a definition is a statement of its own: r = ...)", token_.begin);
  }

  /// The value of a name defined before, or why it has none.
  value named(const token& t) {
    const std::string_view word = text_of(t);
    const auto it = names_.find(word);
    if (it == names_.end()) throw unknown(t);
    advance();
    value v = it->second.v;
    v.begin = t.begin;
    v.end = t.end;
    v.written = spelling::other;
    return v;
  }

  parse_error unknown(const token& t) const {
    const std::string_view word = text_of(t);
    if (word == defining_)
      return error(concat(quoted(t), " is used in its own definition"), t.begin);
    if (const std::size_t later = later_definition(word, t.end); later != std::string_view::npos)
      return error(concat(quoted(t), " is used before its definition (at ", where(later), ")"),
                   t.begin);
    std::size_t after = t.end;
    while (after < text_.size() && is_space(text_[after]))
      ++after;
    if (after < text_.size() && text_[after] == '(')
      return error(concat("unknown function ", quoted(t)), t.begin);
    return error(concat("unknown name ", quoted(t), " (the variables are x, y and z)"), t.begin);
  }

  /// Where `word` is defined after `from`, or npos: the word whole, then '='.
  std::size_t later_definition(std::string_view word, std::size_t from) const {
    for (std::size_t p = text_.find(word, from); p != std::string_view::npos;
         p = text_.find(word, p + 1)) {
      if (p > 0 && (is_letter(text_[p - 1]) || is_digit(text_[p - 1]))) continue;
      std::size_t q = p + word.size();
      if (word_end(q) != q) continue;
      while (q < text_.size() && (text_[q] == ' ' || text_[q] == '\t'))
        ++q;
      if (q < text_.size() && text_[q] == '=') return p;
    }
    return std::string_view::npos;
  }

  // ---- the grammar ----

  // Each rule a step function of stages, resuming where the rule it called
  // returns (an explicit stack: a long sum nests deep): alike on purpose.

  /// The rules of the grammar, as frames on the parser's stack.
  enum class rule : std::uint8_t { sum, product, unary, power, primary };
  /// A rule under way: `stage` says where it resumes when the rule it
  /// called gives its value (0: it starts).
  struct frame {
    rule r;
    std::uint8_t stage = 0;
    bool after_ambiguous_division = false; ///< a product's: no factor may follow
    token op{};                            ///< its operator, '(' or function
    std::size_t open = 0;                  ///< a call's '('
    std::size_t first_argument = 0;        ///< a call's, in arguments_
    value v{};                             ///< its value so far
  };

  /// A level of nesting begins at token_: counted, so that hostile text
  /// meets a clear error before it meets the memory's end.
  void nest() {
    if (++depth_ > max_depth)
      throw error(concat("nesting deeper than ", std::to_string(max_depth), " levels"),
                  token_.begin);
  }

  static bool starts_factor(token_kind k) {
    return k == token_kind::constant || k == token_kind::variable || k == token_kind::function ||
           k == token_kind::name || k == token_kind::open;
  }

  /// sum at token_: runs the rules off the stack of frames until the first
  /// gives its value.
  value sum() {
    frames_.push_back({rule::sum});
    value v{};
    for (;;) {
      // The step reads the value called for in v and may leave its own
      // there; it only changes the frame it is given.
      if (const std::optional<rule> call = step(frames_.back(), v)) {
        frames_.push_back({*call});
        continue;
      }
      frames_.pop_back();
      if (frames_.empty()) return v;
    }
  }

  /// Runs frame f until it calls a rule (returned) or has its value (left
  /// in v, nullopt returned).
  std::optional<rule> step(frame& f, value& v) {
    switch (f.r) {
    case rule::sum:
      return sum_step(f, v);
    case rule::product:
      return product_step(f, v);
    case rule::unary:
      return unary_step(f, v);
    case rule::power:
      return power_step(f, v);
    default:
      return primary_step(f, v);
    }
  }

  // sum := product (('+' | '-') product)*
  std::optional<rule> sum_step(frame& f, value& v) {
    if (f.stage == 0) {
      f.stage = 1;
      return rule::product;
    }
    f.v = f.stage == 1
              ? v
              : binary(f.op.kind == token_kind::plus ? tape_op::add : tape_op::sub, f.v, v);
    if (token_.kind == token_kind::plus || token_.kind == token_kind::minus) {
      f.op = token_;
      advance();
      f.stage = 2;
      return rule::product;
    }
    v = f.v;
    return std::nullopt;
  }

  // product := unary (('*' | '/') unary | power)*; stage 2 resumes after a
  // '*' or '/', stage 3 after an implicit multiplication.
  std::optional<rule> product_step(frame& f, value& v) {
    if (f.stage == 0) {
      f.stage = 1;
      return rule::unary;
    }
    if (f.stage == 1) {
      f.v = v;
    } else if (f.stage == 2) {
      // A numeric fraction (9/4, -9/80) is a coefficient: a factor may
      // follow it. f.v is still as written only if it is the product's first
      // operand (binary() makes every result spelling::other).
      const bool divide = f.op.kind == token_kind::divide;
      const bool numeric_fraction =
          divide && f.v.written != spelling::other && v.written == spelling::literal;
      f.v = binary(divide ? tape_op::div : tape_op::mul, f.v, v);
      f.after_ambiguous_division = divide && !numeric_fraction;
    } else {
      f.v = binary(tape_op::mul, f.v, v);
    }
    if (token_.kind == token_kind::times || token_.kind == token_kind::divide) {
      f.op = token_;
      advance();
      f.stage = 2;
      return rule::unary;
    }
    if (!token_.new_line && starts_factor(token_.kind)) {
      if (f.after_ambiguous_division)
        throw error("a factor right after a division is ambiguous (write a/(b*c) or a/b*c)",
                    token_.begin);
      f.stage = 3;
      return rule::power;
    }
    if (!token_.new_line && token_.kind == token_kind::number)
      throw error(concat("expected an operator before ", quoted(token_)), token_.begin);
    v = f.v;
    return std::nullopt;
  }

  // unary := ('-' | '+') unary | power
  std::optional<rule> unary_step(frame& f, value& v) {
    if (f.stage == 0) {
      if (token_.kind != token_kind::minus && token_.kind != token_kind::plus) {
        f.r = rule::power; // the frame is power's from here
        return power_step(f, v);
      }
      f.op = token_;
      nest();
      advance();
      f.stage = 1;
      return rule::unary;
    }
    const spelling written =
        v.written == spelling::other ? spelling::other : spelling::signed_literal;
    if (f.op.kind == token_kind::minus) v = apply(tape_op::neg, v, 0, f.op.begin, v.end);
    v.begin = f.op.begin;
    v.written = written;
    --depth_;
    return std::nullopt;
  }

  // power := primary ('^' unary)?
  std::optional<rule> power_step(frame& f, value& v) {
    if (f.stage == 0) {
      f.stage = 1;
      return rule::primary;
    }
    if (f.stage == 1) {
      if (token_.kind != token_kind::caret) return std::nullopt; // v, the primary
      f.v = v;
      f.op = token_;
      nest();
      advance();
      f.stage = 2;
      return rule::unary;
    }
    const bool base_is_e = text_.substr(f.v.begin, f.v.end - f.v.begin) == "e";
    v = raise(f.v, v, "'^'", f.op.begin, base_is_e ? " (for e^x write exp(x))" : "", f.v.begin,
              v.end);
    --depth_;
    return std::nullopt;
  }

  // primary := number | x | y | z | pi | e | name | '(' sum ')' | function '(' sum (',' sum)* ')';
  // stage 1 resumes in parentheses, stage 2 after a call's argument.
  std::optional<rule> primary_step(frame& f, value& v) {
    if (f.stage == 1) {
      close(f.op.begin);
      v.begin = f.op.begin;
      v.end = previous_.end;
      v.written = spelling::other; // (9)/4 x is no numeric fraction
      --depth_;
      return std::nullopt;
    }
    if (f.stage == 2) {
      arguments_.push_back(v);
      if (token_.kind == token_kind::comma) {
        advance();
        return rule::sum;
      }
      close(f.open);
      v = call(f.op, f.first_argument);
      --depth_;
      return std::nullopt;
    }
    const token t = token_;
    switch (t.kind) {
    case token_kind::number:
      advance();
      v = {true, t.number, 0, t.begin, t.end, spelling::literal};
      return std::nullopt;
    case token_kind::constant:
      advance();
      v = {true, t.number, 0, t.begin, t.end};
      return std::nullopt;
    case token_kind::variable:
      advance();
      v = {false, 0.0, std::uint32_t(t.variable), t.begin, t.end};
      return std::nullopt;
    case token_kind::name:
      v = named(t);
      return std::nullopt;
    case token_kind::open:
      f.op = t;
      nest();
      advance();
      f.stage = 1;
      return rule::sum;
    case token_kind::function:
      f.op = t;
      advance();
      if (token_.kind != token_kind::open)
        throw error(concat("expected '(' after ", quoted(t)), t.begin);
      f.open = token_.begin;
      nest();
      advance();
      f.first_argument = arguments_.size();
      f.stage = 2;
      return rule::sum;
    default:
      break;
    }
    if (previous_.end > 0) // after an operator, '(', ',', '=' or ';'
      throw error(concat("expected an expression after ", quoted(previous_)), previous_.begin);
    if (t.kind == token_kind::close) throw error("unbalanced ')'", t.begin);
    throw error("expected an expression", t.begin);
  }

  /// Consumes the ')' that closes the '(' at byte `open`.
  void close(std::size_t open) {
    if (token_.kind != token_kind::close) throw error("unbalanced '('", open);
    advance();
  }

  /// The function `name` of the arguments from `first` on, which it takes
  /// off arguments_.
  value call(const token& name, std::size_t first) {
    const tape_function& f = *name.function;
    const std::size_t count = arguments_.size() - first;
    const bool variadic = f.op == tape_op::min || f.op == tape_op::max;
    const std::size_t arguments = std::size_t(f.arguments);
    if (variadic ? count < arguments : count != arguments)
      throw error(concat(quoted(name), " takes ", std::to_string(f.arguments),
                         variadic           ? " or more arguments"
                         : f.arguments == 1 ? " argument"
                                            : " arguments",
                         ", not ", std::to_string(count)),
                  name.begin);
    const value* args = arguments_.data() + first;
    const std::size_t end = previous_.end;
    value v;
    if (f.op == tape_op::pow) {
      v = raise(args[0], args[1], quoted(name), name.begin, "", name.begin, end);
    } else if (f.arguments == 1) {
      v = apply(f.op, args[0], 0, name.begin, end);
    } else {
      v = args[0];
      for (std::size_t k = 1; k < count; ++k)
        v = binary(f.op, v, args[k]);
      v.begin = name.begin;
      v.end = end;
    }
    arguments_.resize(first);
    return v;
  }

  /// base^e for a constant integer e: sqr for 2, pow otherwise. The text
  /// [begin, end) is the power's; errors are at byte `at`.
  value raise(const value& base, const value& e, const std::string& what, std::size_t at,
              const char* hint, std::size_t begin, std::size_t end) {
    if (!e.is_constant)
      throw error(concat("the exponent of ", what, " must be a constant integer", hint), at);
    if (e.c != std::trunc(e.c))
      throw error(concat("the exponent ", shortest(e.c), " of ", what, " is not an integer"), at);
    if (!(std::abs(e.c) <= double(std::numeric_limits<int>::max())))
      throw error(concat("the exponent ", shortest(e.c), " of ", what, " is out of range"), at);
    const int n = int(e.c);
    return n == 2 ? apply(tape_op::sqr, base, 0, begin, end)
                  : apply(tape_op::pow, base, n, begin, end);
  }

  struct definition_of {
    value v;
    std::size_t at; ///< the name's byte in the text
  };

  token token_, previous_;
  std::size_t variables_end_ = 0; ///< the end of the last run of x, y and z read
  std::size_t open_parentheses_ = 0;
  int depth_ = 0;
  std::vector<frame> frames_;
  std::vector<value> arguments_; ///< of the calls under way, innermost last
  std::unordered_map<std::string_view, definition_of> names_;
  std::string_view defining_; ///< the name whose definition is being read
};

/// One operation of Fidget's .vm format: its name, the tape's operation and
/// the operands it takes (var-x, var-y, var-z: none, their variable's
/// index in n).
struct vm_operation {
  std::string_view name;
  tape_op op;
  int operands;
  int n = 0;
};
inline constexpr vm_operation vm_operations[] = {
    {"var-x", tape_op::variable, 0, 0}, {"var-y", tape_op::variable, 0, 1},
    {"var-z", tape_op::variable, 0, 2}, {"const", tape_op::constant, 1},
    {"add", tape_op::add, 2},           {"sub", tape_op::sub, 2},
    {"mul", tape_op::mul, 2},           {"div", tape_op::div, 2},
    {"min", tape_op::min, 2},           {"max", tape_op::max, 2},
    {"neg", tape_op::neg, 1},           {"square", tape_op::sqr, 1},
    {"sqrt", tape_op::sqrt, 1},         {"abs", tape_op::abs, 1},
    {"exp", tape_op::exp, 1},           {"ln", tape_op::log, 1},
    {"sin", tape_op::sin, 1},           {"cos", tape_op::cos, 1},
};
/// Fidget's other operations, which the tape has not.
inline constexpr std::string_view vm_unsupported[] = {"floor", "ceil",    "round", "tan",  "asin",
                                                      "acos",  "atan",    "not",   "rand", "atan2",
                                                      "mod",   "compare", "and",   "or",   "mix"};

/// Reads Fidget's .vm text into SSA nodes, line by line.
class vm_parser : tape_builder {
public:
  explicit vm_parser(std::string_view text) : tape_builder(text, true) {}

  expression parse() {
    check_length("a .vm model");
    std::unordered_map<std::string_view, value> values;
    std::optional<value> last;
    std::vector<std::size_t> words; // [begin, end) pairs of the line's words
    for (std::size_t line = 0; line < text_.size();) {
      const std::size_t line_end = end_of_line(line);
      words.clear();
      for (std::size_t p = line; p < line_end;) {
        if (is_space(text_[p])) {
          ++p;
          continue;
        }
        words.push_back(p);
        while (p < line_end && !is_space(text_[p]))
          ++p;
        words.push_back(p);
      }
      const std::size_t begin = line;
      line = line_end + 1;
      if (words.empty() || text_[words[0]] == '#') continue;
      // Ids may be any words, in UTF-8 too; control bytes would go into
      // the messages that quote them.
      for (std::size_t p = begin; p < line_end; ++p) {
        const auto byte = static_cast<unsigned char>(text_[p]);
        if ((byte < 0x20 && !is_space(text_[p])) || byte == 0x7f) throw unexpected(p);
      }
      const value v = operation(words, values, begin, line_end);
      values.insert_or_assign(word(words, 0), v); // as Fidget: a later line may rename
      last = v;
    }
    if (!last) throw error("a .vm model without operations", text_.size());
    return finish(*last);
  }

private:
  /// Within a line: what Fidget's reader (Rust's split_whitespace) splits at.
  static bool is_space(char c) {
    return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f';
  }
  std::string_view word(const std::vector<std::size_t>& words, std::size_t k) const {
    return text_.substr(words[2 * k], words[2 * k + 1] - words[2 * k]);
  }

  /// The value of the line [begin, end): `id op operands...`.
  value operation(const std::vector<std::size_t>& words,
                  const std::unordered_map<std::string_view, value>& values, std::size_t begin,
                  std::size_t end) {
    const std::size_t count = words.size() / 2;
    if (count < 2)
      throw error(concat("expected an operation after '", word(words, 0), "'"), words[0]);
    const std::string_view name = word(words, 1);
    const vm_operation* o = nullptr;
    for (const vm_operation& known : vm_operations)
      if (known.name == name) o = &known;
    if (o == nullptr) {
      for (const std::string_view other : vm_unsupported)
        if (other == name)
          throw error(concat("unsupported operation '", name, "' (the tape has no ", name, ")"),
                      words[2]);
      throw error(concat("unknown operation '", name, "'"), words[2]);
    }
    if (count - 2 != std::size_t(o->operands))
      throw error(concat("'", name, "' takes ", std::to_string(o->operands),
                         o->operands == 1 ? " operand" : " operands", ", not ",
                         std::to_string(count - 2)),
                  words[2]);
    if (o->op == tape_op::variable) return {false, 0.0, std::uint32_t(o->n), begin, end};
    if (o->op == tape_op::constant) return constant(words[4], words[5], begin, end);
    value a = operand(words, values, 2);
    a.begin = begin; // a folded constant's error quotes the line
    if (o->operands == 1) return apply(o->op, a, 0, begin, end);
    value b = operand(words, values, 3);
    b.end = end;
    return binary(o->op, a, b);
  }

  /// The number [p, q) of a const.
  value constant(std::size_t p, std::size_t q, std::size_t begin, std::size_t end) const {
    double c = 0;
    const auto [stop, ec] = std::from_chars(text_.data() + p, text_.data() + q, c);
    const std::string quoted = concat("'", text_.substr(p, q - p), "'");
    if (stop != text_.data() + q || (ec != std::errc{} && ec != std::errc::result_out_of_range))
      throw error(concat(quoted, " is not a number"), p);
    if (ec != std::errc{}) throw error(concat("number ", quoted, " is out of range"), p);
    if (!std::isfinite(c)) throw error(concat("number ", quoted, " is not finite"), p);
    return {true, c, 0, begin, end};
  }

  /// The value the k-th word names.
  value operand(const std::vector<std::size_t>& words,
                const std::unordered_map<std::string_view, value>& values, std::size_t k) const {
    const std::string_view id = word(words, k);
    const auto it = values.find(id);
    if (it == values.end())
      throw error(concat("unknown operand '", id, "' (not the id of an earlier line)"),
                  words[2 * k]);
    return it->second;
  }
};

} // namespace detail

inline expression::expression(std::vector<detail::tape_node> nodes, std::uint32_t root)
    : nodes_(std::move(nodes)), root_(root), tape_(nodes_, root_) {}

inline expression parse(std::string_view equation) {
  return detail::equation_parser(equation).parse();
}

inline expression parse_vm(std::string_view text) { return detail::vm_parser(text).parse(); }

namespace detail {

/// to_string's writer: the tree below a node of an expression's SSA nodes,
/// with an explicit stack (a long sum is a deep tree), each operand in
/// parentheses only where the grammar needs them to read back the same tree.
class expression_writer {
public:
  explicit expression_writer(const std::vector<tape_node>& nodes) noexcept : nodes_(nodes) {}

  /// The tree below node `root`, as text.
  std::string write(std::uint32_t root) {
    operand(root, 1, false);
    while (!stack_.empty()) {
      const task t = stack_.back();
      stack_.pop_back();
      if (t.what == task::write_text) {
        out_ += t.text;
      } else if (t.what == task::write_number) {
        const bool parens = t.right && std::signbit(t.c);
        out_ += parens ? concat("(", shortest(t.c), ")") : shortest(t.c);
      } else {
        node(t);
      }
    }
    return std::move(out_);
  }

private:
  /// Precedence: 1 sums, 2 products, 3 unary minus (and negative constants),
  /// 4 powers, 5 atoms.
  static int precedence(const tape_node& n) noexcept {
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
  }

  /// What is left to write, last first: text, a number, or a node that needs
  /// precedence `least` to go without parentheses. On the right of a binary
  /// operator a minus sign is parenthesized too (x - (-y), 4*(-x)).
  struct task {
    enum { write_text, write_number, write_node } what;
    std::string_view text;
    double c;
    std::uint32_t node;
    int least;
    bool right;
  };
  void text(std::string_view s) { stack_.push_back({task::write_text, s, 0, 0, 0, false}); }
  void number(double c, bool right) { stack_.push_back({task::write_number, {}, c, 0, 0, right}); }
  void operand(std::uint32_t i, int least, bool right) {
    stack_.push_back({task::write_node, {}, 0, i, least, right});
  }

  /// Node t.node: in parentheses if its precedence is below t.least, else
  /// its operator and operands (pushed last first).
  void node(const task& t) {
    const tape_node& n = nodes_[t.node];
    const int l = precedence(n);
    if (l < t.least || (t.right && l == 3)) {
      text(")");
      operand(t.node, 1, false);
      text("(");
      return;
    }
    switch (n.op) {
    case tape_op::variable:
      out_ += char('x' + n.n);
      break;
    case tape_op::constant:
      out_ += shortest(n.c);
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
      if (is_binary(n.op)) {
        operand(n.b, 1, false);
        text(", ");
      }
      operand(n.a, 1, false);
      text("(");
      text(name_of(n.op));
      break;
    }
  }

  const std::vector<tape_node>& nodes_;
  std::vector<task> stack_;
  std::string out_;
};

} // namespace detail

/// Writes the tree below the root, each operand in parentheses only where
/// the grammar needs them to read back the same tree.
inline std::string to_string(const expression& e) {
  return detail::expression_writer(e.nodes_).write(e.root_);
}

} // namespace rangecast
