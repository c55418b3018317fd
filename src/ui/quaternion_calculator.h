// quaternion_calculator.h: the Orientation panel's calculator for the quaternion algebra of the lecture
// (G. Zachmann, "Rotationen", Computer-Graphik I, University of Bremen): conjugate, norm, inverse, sum,
// scaling and the Hamilton product of any number of factors written left to right, on any quaternions
// (not only unit ones). It evaluates the same table as `quatview rotation quat OP ...`
// (math/quaternion_algebra.h), on operands typed as that command's tokens (1, i, j, k, -i, ...,
// quat:w,x,y,z) separated by spaces; a unit result can be made the orientation.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "ui/panel_context.h"

namespace qv {

struct QuaternionCalculatorState {
  int operation = 5;                                          // into quaternion_operations(): mul
  std::array<char, 512> operands{{'i', ' ', 'j', ' ', 'k'}};  // the lecture's i j k = -1
  std::string result;                                         // the last evaluation's lines, or its refusal
  bool refused = false;
  bool unit_result = false;  // the result is a rotation: "set as orientation" is offered
  glm::dquat value{1.0, 0.0, 0.0, 0.0};
  std::string evaluated_for;  // the text (operation and operands) `result` was made from
};

// Splits the operands' text on spaces (and tabs) into tokens.
std::vector<std::string> calculator_tokens(const std::string& text);

// Evaluates the state's operation on its operands into result / refused / unit_result / value.
void evaluate_calculator(QuaternionCalculatorState& state);

// The collapsible section; `current` is the orientation (its token can be appended).
void draw_quaternion_calculator(const glm::dquat& current, QuaternionCalculatorState& state, PanelOutput& out);

}  // namespace qv
