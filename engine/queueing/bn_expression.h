// The joining probability b_n of a state-dependent balking queue written as an expression in n
// (`flotilla queue simulate --balking bn:1/(n+1)`): numbers, n, + - * / ^, unary minus,
// parentheses, exp(x), min(x, y), max(x, y). Tabulated for n = 0 .. count-1 (the last value
// repeats beyond), so the simulation and the closed form use the same list.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace flotilla::queueing {

// b_0 .. b_{count-1}; nullopt with *error ("at column C: ...", or the n where a value is not in
// [0, 1]) when the text is not an expression or a value is not a probability.
std::optional<std::vector<double>> tabulate_bn_expression(const std::string& text, int count,
                                                          std::string* error);

}  // namespace flotilla::queueing
