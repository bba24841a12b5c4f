#pragma once
// The expression language of IfBegin/ElseIf (PRMan's): numbers, 'single' or "double"
// quoted strings, $variables, comparisons == != < <= > >=, the regular-expression match
// =~ (POSIX extended, matching anywhere in the text), && || ! and parentheses. A comparison
// is numeric when one side is a number and the other is or reads fully as one, otherwise
// textual.
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <variant>

namespace ribfarm::state {

using ExpressionValue = std::variant<double, std::string>;

// Looks up a variable by the name after '$' ("Frame", "user:shot"); nullopt when unknown,
// which the expression reads as the empty string.
using VariableLookup = std::function<std::optional<ExpressionValue>(std::string_view name)>;

struct ConditionResult {
  bool value = false;
  std::string error;  // non-empty: the expression is malformed (value is then false)
};

ConditionResult evaluateCondition(std::string_view expression, const VariableLookup& lookup);

}  // namespace ribfarm::state
