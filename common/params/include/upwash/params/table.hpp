// Declarative parameter tables, in the manner of PX4's module parameters: one row per key holds
// the member it sets, its unit, its accepted range and its help; the default is the member's own
// initial value. One table per parameter set is read by the scenario reader (YAML) and by
// `--set KEY=VALUE`, and writes the resolved scenario, the `--help` text and docs/PARAMETERS.md.
#pragma once

#include "upwash/params/numbers.hpp"
#include "upwash/params/words.hpp"

#include <Eigen/Core>

#include <functional>
#include <map>
#include <memory>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace upwash::params {

/// A value as a file or the command line gives it: one scalar, a list of scalars, or neither.
struct Value {
  enum class Shape { Scalar, List, Other };
  Shape shape = Shape::Scalar;
  std::string scalar;                             ///< Shape::Scalar: its text
  std::vector<std::optional<std::string>> items;  ///< Shape::List: each item's text (nullopt: not a scalar)
};

/// A refused value: what() is the reason; `where` follows the key in the message ("" or "[2]").
class RowError : public std::invalid_argument {
 public:
  /// `where`: the part of the key the reason is about ("" for the whole value, "[i]" for an entry).
  RowError(std::string where, const std::string& reason) : std::invalid_argument(reason), where_(std::move(where)) {}
  /// "" or "[i]".
  const std::string& where() const { return where_; }

 private:
  std::string where_;
};

/// Where a table reads from: one mapping of a scenario file, or `--set` assignments.
class Source {
 public:
  virtual ~Source() = default;
  /// The value under `key`, remembered as read; nullopt when absent.
  virtual std::optional<Value> take(const std::string& key) = 0;
  /// The mapping under `key`, remembered as read; an empty one when absent.
  virtual std::unique_ptr<Source> section(const std::string& key) = 0;
  /// Refuses the value at `key` (relative to this mapping) for `reason`: throws.
  [[noreturn]] virtual void fail(const std::string& key, const std::string& reason) const = 0;
  /// Refuses the first key that no take() or section() asked for.
  virtual void finish() const = 0;
};

/// What parsing a value needs besides its text.
struct Context {
  const double* span_m = nullptr;  ///< the span "2.4b" counts in, read when the value is parsed; nullptr: no spans
};

/// A length: a number is metres, "2.4b" is spans of `span_m`. Throws std::invalid_argument:
/// "expected a length (metres, or spans as '2.4b'), got 'TEXT'" or "must be finite, got 'TEXT'".
double parse_length(const std::string& text, double span_m);

/// A row as the key lists show it (nested sections flattened to "dither.amplitude").
struct RowInfo {
  std::string key, unit, default_text, range, help;
};

/// One parameter of the set T.
template <class T>
struct Row {
  std::string key;
  std::string unit;   ///< "m/s", "-" ... ("" for words, text and sections)
  std::string range;  ///< the accepted values in words: "> 0", ">= 1", "nr|classic" ("" for any)
  std::string help;
  /// Parses `value` into `t`. Throws RowError or std::invalid_argument (the reason). Empty for sections.
  std::function<void(T&, const Value&, const Context&)> parse;
  /// Refuses a value of `t` outside the range (throws as parse does). May be empty.
  std::function<void(const T&)> check;
  /// The value as YAML text: a scalar, "[a, b]" or "{key: value, ...}".
  std::function<std::string(const T&)> show;
  /// Sections only: reads the nested mapping of `source`.
  std::function<void(T&, Source&, const Context&)> read_section;
  /// Sections only: the nested rows, flattened, with `t`'s values as defaults.
  std::function<std::vector<RowInfo>(const T&)> nested;
};

/// The rows of one parameter set.
template <class T>
class Table {
 public:
  explicit Table(std::vector<Row<T>> rows) : rows_(std::move(rows)) {}

  /// The rows in reading (and writing) order.
  const std::vector<Row<T>>& rows() const { return rows_; }
  /// The row of `key`, or nullptr.
  const Row<T>* find(std::string_view key) const {
    for (const Row<T>& r : rows_)
      if (r.key == key) return &r;
    return nullptr;
  }
  /// The keys in order.
  std::vector<std::string> keys() const {
    std::vector<std::string> out;
    for (const Row<T>& r : rows_) out.push_back(r.key);
    return out;
  }
  /// Reads every row `source` holds into `t` and range-checks every row, in table order; the first
  /// refusal goes to source.fail(KEY, REASON). Does not call source.finish().
  void read(T& t, Source& source, const Context& context = {}) const {
    for (const Row<T>& row : rows_) {
      if (row.read_section) {
        row.read_section(t, source, context);
        continue;
      }
      const std::optional<Value> value = source.take(row.key);
      try {
        if (value) row.parse(t, *value, context);
        if (row.check) row.check(t);
      } catch (const RowError& e) {
        source.fail(row.key + e.where(), e.what());
      } catch (const std::invalid_argument& e) {
        source.fail(row.key, e.what());
      }
    }
  }
  /// Range-checks every row of `t`; the first refusal is passed to `refuse(KEY, REASON)`, which throws.
  void validate(const T& t, const std::function<void(const std::string&, const std::string&)>& refuse) const {
    for (const Row<T>& row : rows_) {
      if (!row.check) continue;
      try {
        row.check(t);
      } catch (const std::invalid_argument& e) {
        refuse(row.key, e.what());
      }
    }
  }
  /// Every key with its value as YAML text, in order.
  std::vector<std::pair<std::string, std::string>> entries(const T& t) const {
    std::vector<std::pair<std::string, std::string>> out;
    for (const Row<T>& r : rows_) out.emplace_back(r.key, r.show(t));
    return out;
  }
  /// "{key: value, ...}".
  std::string inline_yaml(const T& t) const {
    std::string out;
    for (const auto& [key, text] : entries(t)) out += (out.empty() ? "{" : ", ") + key + ": " + text;
    return out.empty() ? "{}" : out + "}";
  }
  /// The rows, sections flattened, with `values` (usually T{}) as the defaults.
  std::vector<RowInfo> describe(const T& values) const {
    std::vector<RowInfo> out;
    for (const Row<T>& r : rows_) {
      if (r.nested) {
        for (RowInfo info : r.nested(values)) {
          info.key = r.key + "." + info.key;
          out.push_back(std::move(info));
        }
      } else {
        out.push_back({r.key, r.unit, r.show(values), r.range, r.help});
      }
    }
    return out;
  }

 private:
  std::vector<Row<T>> rows_;
};

/// The bound a number must keep.
enum class Bound { Any, Positive, NonNegative };
/// What the entries of a list are.
enum class Entries { Numbers, PositiveNumbers, Lengths };

namespace detail {

/// The member `access` reaches in `t`: a pointer to member, or a callable `(auto& t) -> auto&`.
template <class Access, class T>
decltype(auto) at(const Access& access, T& t) {
  if constexpr (std::is_member_object_pointer_v<Access>)
    return (t.*access);
  else
    return access(t);
}

std::string bound_text(Bound bound);
/// Throws std::invalid_argument "must be > 0, got V" when `v` breaks `bound`.
void check_bound(double v, Bound bound);
/// The scalar text of `v`; otherwise throws RowError("", not_scalar).
const std::string& scalar(const Value& v, const char* not_scalar);
/// The list entries of `v` as numbers (lengths in spans of `context`), at least one; throws RowError.
std::vector<double> numbers(const Value& v, Entries entries, const Context& context, const std::string& shape_error);
/// Throws RowError("", "entries must be > 0") unless every entry is.
void check_positive_entries(const std::vector<double>& xs, Entries entries);
/// "[a, b, c]".
template <class List>
std::string list_text(const List& xs) {
  std::string out = "[";
  for (int i = 0; i < static_cast<int>(xs.size()); ++i) out += (i ? ", " : "") + format_double(xs[i]);
  return out + "]";
}

}  // namespace detail

/// Row builders for the set T. `access` is a pointer to member or a generic lambda
/// `[](auto& t) -> auto& { return t.filter.p0; }` (for members of members).
template <class T>
struct Rows {
  /// A number within `bound`.
  template <class Access>
  static Row<T> number(std::string key, Access access, std::string unit, Bound bound, std::string help) {
    Row<T> r{std::move(key), std::move(unit), detail::bound_text(bound), std::move(help), {}, {}, {}, {}, {}};
    r.parse = [access](T& t, const Value& v, const Context&) {
      detail::at(access, t) = parse_double(detail::scalar(v, "expected a number"));
    };
    r.check = [access, bound](const T& t) { detail::check_bound(detail::at(access, t), bound); };
    r.show = [access](const T& t) { return format_double(detail::at(access, t)); };
    return r;
  }

  /// An angle given in degrees, held in radians.
  template <class Access>
  static Row<T> degrees(std::string key, Access access_rad, std::string help) {
    Row<T> r{std::move(key), "deg", "", std::move(help), {}, {}, {}, {}, {}};
    r.parse = [access_rad](T& t, const Value& v, const Context&) {
      detail::at(access_rad, t) = parse_double(detail::scalar(v, "expected a number")) * kDegToRad;
    };
    r.show = [access_rad](const T& t) { return format_double(detail::at(access_rad, t) / kDegToRad); };
    return r;
  }

  /// A length: metres, or spans as "2.4b".
  template <class Access>
  static Row<T> length(std::string key, Access access, std::string help) {
    Row<T> r{std::move(key), "m or b", "", std::move(help), {}, {}, {}, {}, {}};
    r.parse = [access](T& t, const Value& v, const Context& c) {
      const std::string& text = detail::scalar(v, "expected a length (metres, or spans as '2.4b')");
      detail::at(access, t) = parse_length(text, c.span_m ? *c.span_m : 0.0);
    };
    r.show = [access](const T& t) { return format_double(detail::at(access, t)); };
    return r;
  }

  /// A whole number in [min, max] (int or std::uint64_t member).
  template <class Access>
  static Row<T> integer(std::string key, Access access, long long min, long long max, std::string help) {
    Row<T> r{std::move(key), "-", ">= " + std::to_string(min), std::move(help), {}, {}, {}, {}, {}};
    using Int = std::remove_cvref_t<decltype(detail::at(access, std::declval<T&>()))>;
    r.parse = [access](T& t, const Value& v, const Context&) {
      const std::string& text = detail::scalar(v, "expected an integer");
      if constexpr (std::is_unsigned_v<Int>)
        detail::at(access, t) = static_cast<Int>(parse_uint(text));
      else
        detail::at(access, t) = static_cast<Int>(parse_int(text));
    };
    r.check = [access, min, max](const T& t) {
      const auto v = static_cast<long long>(detail::at(access, t));
      if (v < min) throw std::invalid_argument("must be >= " + std::to_string(min) + ", got " + std::to_string(v));
      if (v > max) throw std::invalid_argument("must be <= " + std::to_string(max) + ", got " + std::to_string(v));
    };
    r.show = [access](const T& t) { return std::to_string(detail::at(access, t)); };
    return r;
  }

  /// Free text; `valid` returns the reason a value is refused ("" if accepted).
  template <class Access>
  static Row<T> text(std::string key, Access access, std::string help,
                     std::function<std::string(const std::string&)> valid = {}) {
    Row<T> r{std::move(key), "", "", std::move(help), {}, {}, {}, {}, {}};
    r.parse = [access](T& t, const Value& v, const Context&) {
      detail::at(access, t) = detail::scalar(v, "expected a string");
    };
    if (valid)
      r.check = [access, valid](const T& t) {
        const std::string reason = valid(detail::at(access, t));
        if (!reason.empty()) throw std::invalid_argument(reason);
      };
    r.show = [access](const T& t) { return std::string(detail::at(access, t)); };
    return r;
  }

  /// One word of an enum's word table (`words` must outlive the row: a static table).
  template <class Access, class Words>
  static Row<T> word(std::string key, Access access, const Words& words, std::string help) {
    Row<T> r{std::move(key), "", word_list(words, "|"), std::move(help), {}, {}, {}, {}, {}};
    const Words* w = &words;
    r.parse = [access, w](T& t, const Value& v, const Context&) {
      detail::at(access, t) = parse_word(*w, v.shape == Value::Shape::Scalar ? v.scalar : std::string());
    };
    r.show = [access, w](const T& t) { return std::string(word_of(*w, detail::at(access, t))); };
    return r;
  }

  /// A fixed-size vector (Eigen::Matrix<double, N, 1>) given as a list of N entries.
  template <class Access>
  static Row<T> vector(std::string key, Access access, Entries entries, std::string unit, std::string help) {
    using Vector = std::remove_cvref_t<decltype(detail::at(access, std::declval<T&>()))>;
    constexpr int n = Vector::RowsAtCompileTime;
    Row<T> r{std::move(key),
             std::move(unit),
             entries == Entries::PositiveNumbers ? "entries > 0" : "",
             std::move(help),
             {},
             {},
             {},
             {},
             {}};
    r.parse = [access, entries](T& t, const Value& v, const Context& c) {
      const std::string shape = "expected a list of " + std::to_string(n) + " numbers";
      if (v.shape != Value::Shape::List || v.items.size() != static_cast<std::size_t>(n)) throw RowError("", shape);
      const std::vector<double> xs = detail::numbers(v, entries, c, shape);
      detail::check_positive_entries(xs, entries);
      for (int i = 0; i < n; ++i) detail::at(access, t)[i] = xs[static_cast<std::size_t>(i)];
    };
    r.show = [access](const T& t) { return detail::list_text(detail::at(access, t)); };
    return r;
  }

  /// A list of one or more numbers (std::vector<double>); `size_reason(t, n)` refuses a count ("" accepts).
  template <class Access>
  static Row<T> list(std::string key, Access access, Entries entries, std::string unit, std::string help,
                     std::function<std::string(const T&, std::size_t)> size_reason) {
    Row<T> r{std::move(key),
             std::move(unit),
             entries == Entries::PositiveNumbers ? "entries > 0" : "",
             std::move(help),
             {},
             {},
             {},
             {},
             {}};
    r.parse = [access, entries, size_reason](T& t, const Value& v, const Context& c) {
      std::vector<double> xs = detail::numbers(v, entries, c, "expected a list of numbers");
      if (const std::string reason = size_reason(t, xs.size()); !reason.empty()) throw RowError("", reason);
      detail::check_positive_entries(xs, entries);
      detail::at(access, t) = std::move(xs);
    };
    r.show = [access](const T& t) { return detail::list_text(detail::at(access, t)); };
    return r;
  }

  /// A nested mapping read by `table` (a static table that outlives the row).
  template <class Access, class U>
  static Row<T> section(std::string key, Access access, const Table<U>& table, std::string help) {
    Row<T> r{key, "", "", std::move(help), {}, {}, {}, {}, {}};
    const Table<U>* sub = &table;
    r.read_section = [access, sub, key](T& t, Source& source, const Context& c) {
      const std::unique_ptr<Source> s = source.section(key);
      sub->read(detail::at(access, t), *s, c);
      s->finish();
    };
    r.show = [access, sub](const T& t) { return sub->inline_yaml(detail::at(access, t)); };
    r.nested = [access, sub](const T& t) { return sub->describe(detail::at(access, t)); };
    return r;
  }

 private:
  static constexpr double kDegToRad = std::numbers::pi / 180.0;
};

/// `--set`-style assignments as a Source: "KEY=VALUE", KEY dotted for sections ("dither.amplitude"),
/// VALUE a scalar or a list "[a, b]". fail() throws std::invalid_argument("PREFIX" + KEY + ": " + REASON).
class Assignments : public Source {
 public:
  /// `prefix` starts every error ("--set "); the assignments are kept in order, the last of a key wins.
  Assignments(const std::vector<std::string>& assignments, std::string prefix);
  std::optional<Value> take(const std::string& key) override;
  std::unique_ptr<Source> section(const std::string& key) override;
  [[noreturn]] void fail(const std::string& key, const std::string& reason) const override;
  /// Refuses the first unread key: "PREFIX KEY: unknown key (valid: ...)" with `valid_keys` when given.
  void finish() const override;
  /// Keys listed by finish() as the valid ones.
  void set_valid_keys(std::string valid_keys) { valid_keys_ = std::move(valid_keys); }

 private:
  struct Shared;
  Assignments(std::shared_ptr<Shared> shared, std::string path);
  std::shared_ptr<Shared> shared_;
  std::string path_;  // "" or "dither."
  std::string valid_keys_;
};

/// The key lists of parameter sets as Markdown: for each set a heading and a table of key, unit,
/// default, range and help.
struct ParameterSet {
  std::string name;   ///< where it sits in a scenario file, e.g. "followers[].nr"
  std::string title;  ///< what it is
  std::vector<RowInfo> rows;
};
/// The Markdown text of `sets` (docs/PARAMETERS.md is this text; a test checks).
std::string markdown(const std::vector<ParameterSet>& sets);

}  // namespace upwash::params
