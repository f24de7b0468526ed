#pragma once
// How MabRrt's extensions plug into the paper's core (Alg. 1-3): a Phase (Phase.h) runs once after clear(),
// before or after the scale search; an Arm (Arm.h) is one more arm the bandit pulls. Both reach the search
// through mabrrt::Core (Core.h) and the Context of the call.
#include "planners/mabrrt/Arm.h"
#include "planners/mabrrt/Phase.h"
