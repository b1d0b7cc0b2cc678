// The constants of recognition and planning as the demons and planning name them. The one reader of
// frame `parameters` (its rules and defaults) is recognition::Parameters::from_knowledge_base
// (engine/recognition/parameters.hpp); these are its types, not a second reader.
#pragma once

#include "engine/recognition/parameters.hpp"

namespace apo::demons {

using FingerGeometry = recognition::FingerGeometry;
using Gripper = recognition::Gripper;
using SuctionCup = recognition::SuctionCup;
using PlanningParameters = recognition::Parameters;

}  // namespace apo::demons
