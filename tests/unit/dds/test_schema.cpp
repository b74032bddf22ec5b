// The code generated from idl/upwash.idl (common/dds/idlgen): every message
// through the built vendor's to_wire/from_wire, every string bound enforced,
// every double checked by finite(). The fields are walked with the generated
// visit_fields(), so a field added to the IDL is covered without a change here.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <type_traits>

#include "samples.hpp"
#include "through_wire.hpp"
#include "upwash/dds/error.hpp"
#include "upwash/dds/fields.hpp"
#include "upwash/dds/finite.hpp"
#include "upwash/dds/topics.hpp"

namespace upwash::dds::testing {
namespace {

template <class T>
constexpr bool is_double_array = requires(T t) {
  { t.size() } -> std::convertible_to<std::size_t>;
  requires std::is_same_v<typename T::value_type, double>;
};

/// A Msg whose every field differs from its default and from every other field,
/// with strings of their full wire length and doubles whose fractional part
/// survives only an exact copy.
template <class Msg>
Msg distinct_sample() {
  Msg m{};
  int n = 0;
  visit_fields(m, [&n](const FieldInfo& field, auto& value) {
    using T = std::remove_cvref_t<decltype(value)>;
    ++n;
    if constexpr (std::is_same_v<T, std::string>) {
      value = field.name;
      value.resize(field.max_length, static_cast<char>('a' + n % 26));
    } else if constexpr (std::is_same_v<T, double>) {
      value = -1000.0 * n - 0.1234567890123;
    } else if constexpr (std::is_enum_v<T>) {
      value = static_cast<T>(1);  // the second enumerator: not the default
    } else if constexpr (std::is_same_v<T, std::int32_t>) {
      value = -100'000 * n;
    } else if constexpr (std::is_same_v<T, std::uint64_t>) {
      value = 0xF000'0000'0000'0000ULL + static_cast<std::uint64_t>(n);
    } else {
      static_assert(is_double_array<T>, "a field type test_schema.cpp does not know");
      for (double& v : value) v = 1000.0 * ++n + 0.987654321;
    }
  });
  return m;
}

/// Calls change(value) on the `index`-th field (or array element) of m that is a T.
template <class T, class Msg, class Change>
void change_nth(Msg& m, int index, Change change) {
  int seen = 0;
  visit_fields(m, [&](const FieldInfo& field, auto& value) {
    using V = std::remove_cvref_t<decltype(value)>;
    if constexpr (std::is_same_v<V, T>) {
      if (seen++ == index) change(field, value);
    } else if constexpr (is_double_array<V> && std::is_same_v<T, double>) {
      for (double& v : value) {
        if (seen++ == index) change(field, v);
      }
    }
  });
}

/// How many fields (or array elements) of Msg are a T.
template <class T, class Msg>
int count_of() {
  Msg m{};
  int count = 0;
  for (int i = 0;; ++i) {
    bool found = false;
    change_nth<T>(m, i, [&](const FieldInfo&, auto&) { found = true; });
    if (!found) return count;
    ++count;
  }
}

TEST(Schema, EveryMessageSurvivesToWireAndBack) {
  int messages = 0;
  for_each_message([&]<class Msg>() {
    ++messages;
    const Msg sample = distinct_sample<Msg>();
    EXPECT_NE(sample, Msg{}) << topic_name(topic_of<Msg>);
    EXPECT_EQ(detail::through_wire(sample), sample) << topic_name(topic_of<Msg>);
  });
  EXPECT_EQ(messages, static_cast<int>(kTopicCount));
}

TEST(Schema, EveryStringLongerThanItsBoundIsRefused) {
  int strings = 0;
  for_each_message([&]<class Msg>() {
    for (int i = 0; i < count_of<std::string, Msg>(); ++i) {
      ++strings;
      Msg sample = distinct_sample<Msg>();
      std::string field;
      change_nth<std::string>(sample, i, [&](const FieldInfo& info, std::string& value) {
        field = info.name;
        value.resize(info.max_length + 1, 'z');
      });
      EXPECT_THROW(detail::through_wire(sample), Error) << topic_name(topic_of<Msg>) << "." << field;
    }
  });
  EXPECT_GT(strings, 0);
}

TEST(Schema, FiniteRejectsANaNOrInfinityInEveryDouble) {
  int doubles = 0;
  for_each_message([&]<class Msg>() {
    EXPECT_TRUE(finite(distinct_sample<Msg>())) << topic_name(topic_of<Msg>);
    for (int i = 0; i < count_of<double, Msg>(); ++i) {
      ++doubles;
      for (const double bad : {std::numeric_limits<double>::quiet_NaN(), -std::numeric_limits<double>::infinity()}) {
        Msg sample = distinct_sample<Msg>();
        std::string field;
        change_nth<double>(sample, i, [&](const FieldInfo& info, double& value) {
          field = info.name;
          value = bad;
        });
        EXPECT_FALSE(finite(sample)) << topic_name(topic_of<Msg>) << "." << field << " = " << bad;
      }
    }
  });
  EXPECT_GT(doubles, 0);
}

}  // namespace
}  // namespace upwash::dds::testing
