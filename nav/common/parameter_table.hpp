// A table of tunable parameters over a config struct C: each parameter is defined once, with its
// key, unit, meaning, range and where it lives in C; its default is the value in a
// default-constructed C. Two readers share one table (docs/cli.md, "Parameters"):
//   - the program's registry (tools/cli/parameters.cpp) reads scenario `nav:`/`sensors:` sections
//     and `--set KEY=VALUE` against the kind and range, and `bipednav config` prints the table;
//   - the validating factory of C's owner (Navigator::Create, Simulation::Create) checks every
//     value against the same range, so a config built in code meets the bounds a file must.
// Values travel as double: numbers as they are, integers exactly, flags as 0/1 and choices as
// the index into `choices`. No YAML or I/O here.
#pragma once

#include <cmath>
#include <functional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "nav/common/result.hpp"

namespace bipednav {

enum class ParameterKind { kNumber, kInteger, kFlag, kChoice };

template <class C>
struct Parameter {
  std::string key;          // under its section, e.g. "max_vel_x" or "passing.stand_off"
  ParameterKind kind = ParameterKind::kNumber;
  std::string unit;         // "m/s"; empty for counts, flags, choices and pure numbers
  std::string meaning;      // one line, what it does
  double lo = 0.0, hi = 0.0;          // inclusive range of numbers and integers
  std::vector<std::string> choices;   // names of a kChoice's values, in index order
  std::function<double(const C&)> get;
  std::function<void(C&, double)> set;  // the value is within the range (or a valid index)

  /// "m/s, TEB forward limit, in [0.01, 2]" (what `bipednav config` prints after the value).
  std::string Describe() const {
    std::ostringstream out;
    if (!unit.empty()) out << unit << ", ";
    out << meaning;
    if (kind == ParameterKind::kNumber || kind == ParameterKind::kInteger) out << ", in [" << lo << ", " << hi << "]";
    if (kind == ParameterKind::kChoice) {
      out << ":";
      for (std::size_t i = 0; i < choices.size(); ++i) out << (i ? " | " : " ") << choices[i];
    }
    return out.str();
  }

  /// The value as text: "0.5", "3", "true", "loam".
  std::string Format(const C& c) const {
    const double v = get(c);
    switch (kind) {
      case ParameterKind::kFlag: return v != 0.0 ? "true" : "false";
      case ParameterKind::kChoice: return choices.at(static_cast<std::size_t>(v));
      case ParameterKind::kInteger: return std::to_string(static_cast<long long>(v));
      case ParameterKind::kNumber: break;
    }
    std::ostringstream out;
    out << v;
    return out.str();
  }

  /// Whether `v` is a value this parameter can take (range, integrality, flag, index).
  bool Admits(double v) const {
    switch (kind) {
      case ParameterKind::kNumber: return std::isfinite(v) && v >= lo && v <= hi;
      case ParameterKind::kInteger: return std::isfinite(v) && v == std::floor(v) && v >= lo && v <= hi;
      case ParameterKind::kFlag: return v == 0.0 || v == 1.0;
      case ParameterKind::kChoice: return v >= 0.0 && v == std::floor(v) && v < static_cast<double>(choices.size());
    }
    return false;
  }
};

// Builders for the common kinds; `field` returns the member the parameter lives in.
template <class C, class F>
Parameter<C> NumberParameter(std::string key, std::string unit, std::string meaning, double lo, double hi, F field) {
  Parameter<C> p;
  p.key = std::move(key);
  p.kind = ParameterKind::kNumber;
  p.unit = std::move(unit);
  p.meaning = std::move(meaning);
  p.lo = lo;
  p.hi = hi;
  p.get = [field](const C& c) { return static_cast<double>(field(const_cast<C&>(c))); };
  p.set = [field](C& c, double v) { field(c) = v; };
  return p;
}

template <class C, class F>
Parameter<C> IntegerParameter(std::string key, std::string unit, std::string meaning, int lo, int hi, F field) {
  Parameter<C> p = NumberParameter<C>(std::move(key), std::move(unit), std::move(meaning), lo, hi, field);
  p.kind = ParameterKind::kInteger;
  p.set = [field](C& c, double v) { field(c) = static_cast<int>(v); };
  return p;
}

template <class C, class F>
Parameter<C> FlagParameter(std::string key, std::string meaning, F field) {
  Parameter<C> p;
  p.key = std::move(key);
  p.kind = ParameterKind::kFlag;
  p.meaning = std::move(meaning);
  p.lo = 0.0;
  p.hi = 1.0;
  p.get = [field](const C& c) { return field(const_cast<C&>(c)) ? 1.0 : 0.0; };
  p.set = [field](C& c, double v) { field(c) = v != 0.0; };
  return p;
}

/// A choice among the enum values `values` (in the order `bipednav config` lists them), each
/// named by its ToString (found by argument-dependent lookup beside the enum).
template <class C, class E, class F>
Parameter<C> ChoiceParameter(std::string key, std::string meaning, std::vector<E> values, F field) {
  Parameter<C> p;
  p.key = std::move(key);
  p.kind = ParameterKind::kChoice;
  p.meaning = std::move(meaning);
  for (const E e : values) p.choices.emplace_back(ToString(e));
  p.get = [field, values](const C& c) {
    const E e = field(const_cast<C&>(c));
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (values[i] == e) return static_cast<double>(i);
    }
    return static_cast<double>(values.size());  // not a choice: Admits refuses it
  };
  p.set = [field, values](C& c, double v) { field(c) = values.at(static_cast<std::size_t>(v)); };
  return p;
}

/// Every value of `c` against its parameter's range; the error names each offending key with
/// `prefix` ("nav.max_vel_x must be in [0.01, 2], got 9"), one per line.
template <class C>
Result<void> CheckParameters(const std::vector<Parameter<C>>& table, const C& c, const std::string& prefix) {
  std::ostringstream errors;
  for (const Parameter<C>& p : table) {
    const double v = p.get(c);
    if (p.Admits(v)) continue;
    if (errors.tellp() > 0) errors << "\n";
    errors << prefix << p.key;
    switch (p.kind) {
      case ParameterKind::kNumber: errors << " must be in [" << p.lo << ", " << p.hi << "], got " << v; break;
      case ParameterKind::kInteger: errors << " must be an integer in [" << p.lo << ", " << p.hi << "], got " << v; break;
      case ParameterKind::kFlag: errors << " must be true or false"; break;
      case ParameterKind::kChoice: errors << " is not one of its choices"; break;
    }
  }
  if (errors.tellp() == 0) return {};
  return MakeError(errors.str());
}

}  // namespace bipednav
