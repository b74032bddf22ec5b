#include "upwash/params/table.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <set>

namespace upwash::params {

double parse_length(const std::string& text, double span_m) {
  const std::string refused = "expected a length (metres, or spans as '2.4b'), got '" + text + "'";
  std::string t = text;
  while (!t.empty() && std::isspace(static_cast<unsigned char>(t.back()))) t.pop_back();
  const bool spans = !t.empty() && t.back() == 'b';
  if (spans) t.pop_back();
  double v = 0.0;
  try {
    v = parse_double(t);
  } catch (const std::invalid_argument& e) {
    if (std::string(e.what()).rfind("must be finite", 0) == 0)
      throw std::invalid_argument("must be finite, got '" + text + "'");
    throw std::invalid_argument(refused);
  }
  return spans ? v * span_m : v;
}

namespace detail {

std::string bound_text(Bound bound) {
  switch (bound) {
    case Bound::Positive:
      return "> 0";
    case Bound::NonNegative:
      return ">= 0";
    case Bound::Any:
      break;
  }
  return "";
}

void check_bound(double v, Bound bound) {
  if (bound == Bound::Positive && !(v > 0.0)) throw std::invalid_argument("must be > 0, got " + format_double(v));
  if (bound == Bound::NonNegative && v < 0.0) throw std::invalid_argument("must be >= 0, got " + format_double(v));
}

const std::string& scalar(const Value& v, const char* not_scalar) {
  if (v.shape != Value::Shape::Scalar) throw RowError("", not_scalar);
  return v.scalar;
}

std::vector<double> numbers(const Value& v, Entries entries, const Context& context, const std::string& shape_error) {
  if (v.shape != Value::Shape::List || v.items.empty()) throw RowError("", shape_error);
  std::vector<double> out;
  for (std::size_t i = 0; i < v.items.size(); ++i) {
    std::string where(1, '[');
    where.append(std::to_string(i)).push_back(']');
    const bool lengths = entries == Entries::Lengths;
    if (!v.items[i])
      throw RowError(where, lengths ? "expected a length (metres, or spans as '2.4b')" : "expected a number");
    try {
      out.push_back(lengths ? parse_length(*v.items[i], context.span_m ? *context.span_m : 0.0)
                            : parse_double(*v.items[i]));
    } catch (const std::invalid_argument& e) {
      throw RowError(where, e.what());
    }
  }
  return out;
}

void check_positive_entries(const std::vector<double>& xs, Entries entries) {
  if (entries != Entries::PositiveNumbers) return;
  for (double x : xs)
    if (!(x > 0.0)) throw RowError("", "entries must be > 0");
}

}  // namespace detail

// ---- Assignments ----

struct Assignments::Shared {
  std::string prefix;
  std::vector<std::string> order;  // keys in the order given
  std::map<std::string, std::string> values;
  std::set<std::string> read;
};

namespace {

/// `text` without leading and trailing blanks.
std::string trimmed(const std::string& text) {
  const auto first = text.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return text.substr(first, text.find_last_not_of(" \t") - first + 1);
}

/// "[a, b]" -> a list; anything else -> a scalar.
Value value_of(const std::string& text) {
  Value v;
  if (text.size() >= 2 && text.front() == '[' && text.back() == ']') {
    v.shape = Value::Shape::List;
    const std::string inner = text.substr(1, text.size() - 2);
    std::size_t start = 0;
    while (start <= inner.size()) {
      const std::size_t comma = std::min(inner.find(',', start), inner.size());
      const std::string part = trimmed(inner.substr(start, comma - start));
      if (!(part.empty() && comma == inner.size() && v.items.empty())) v.items.emplace_back(part);
      start = comma + 1;
    }
    return v;
  }
  v.scalar = text;
  return v;
}

}  // namespace

Assignments::Assignments(const std::vector<std::string>& assignments, std::string prefix)
    : shared_(std::make_shared<Shared>()) {
  shared_->prefix = std::move(prefix);
  for (const std::string& a : assignments) {
    const auto eq = a.find('=');
    if (eq == std::string::npos || eq == 0) throw std::invalid_argument(shared_->prefix + a + ": expected KEY=VALUE");
    const std::string key = a.substr(0, eq);
    if (!shared_->values.count(key)) shared_->order.push_back(key);
    shared_->values[key] = a.substr(eq + 1);
  }
}

Assignments::Assignments(std::shared_ptr<Shared> shared, std::string path)
    : shared_(std::move(shared)), path_(std::move(path)) {}

std::optional<Value> Assignments::take(const std::string& key) {
  const std::string full = path_ + key;
  const auto it = shared_->values.find(full);
  if (it == shared_->values.end()) return std::nullopt;
  shared_->read.insert(full);
  return value_of(it->second);
}

std::unique_ptr<Source> Assignments::section(const std::string& key) {
  return std::unique_ptr<Source>(new Assignments(shared_, path_ + key + "."));
}

void Assignments::fail(const std::string& key, const std::string& reason) const {
  throw std::invalid_argument(shared_->prefix + path_ + key + ": " + reason);
}

void Assignments::finish() const {
  if (!path_.empty()) return;  // the outermost source checks every key
  for (const std::string& key : shared_->order)
    if (!shared_->read.count(key))
      fail(key, valid_keys_.empty() ? "unknown key" : "unknown key (valid: " + valid_keys_ + ")");
}

// ---- Markdown ----

namespace {

std::string cell(std::string text) {
  std::string out;
  for (char c : text) {
    if (c == '|') out.push_back('\\');
    out.push_back(c);
  }
  return out;
}

}  // namespace

std::string markdown(const std::vector<ParameterSet>& sets) {
  std::string out;
  for (const ParameterSet& set : sets) {
    out += "### `" + set.name + "`: " + set.title + "\n\n";
    out += "| key | unit | default | range | meaning |\n|---|---|---|---|---|\n";
    for (const RowInfo& r : set.rows)
      out += "| `" + r.key + "` | " + cell(r.unit) + " | `" + cell(r.default_text) + "` | " + cell(r.range) + " | " +
             cell(r.help) + " |\n";
    out += "\n";
  }
  return out;
}

}  // namespace upwash::params
