// The scenarios' rules under one name, scenarios::rules: the POMDP core's shared ones
// (pomdp/rules.h: regions, slip, readings, outcomes) and each scenario's own
// (lightdark_rules.h, dronetag_rules.h). The generative models and the MuJoCo environment both
// call them, so both sides follow one rule.
#pragma once

#include "planner/pomdp/rules.h"

namespace ropras3::planner::scenarios::rules {

using namespace pomdp::rules;

}  // namespace ropras3::planner::scenarios::rules
