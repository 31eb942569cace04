#pragma once
/// @file
/// Everything in skitter::anim: second-order dynamics (scalar, vector, rotation, batched), IK
/// (two-bone and FABRIK), gait, ground-plane fitting, creatures as data (definitions, creature
/// files, components) with the locomotion systems that walk them, the one-creature Spider facade,
/// and the rig that maps its pose onto a skinned mesh. Link `skitter::anim` (it brings
/// skitter::physics and skitter::core).

#include "skitter/anim/creature.hpp"
#include "skitter/anim/creature_components.hpp"
#include "skitter/anim/creature_file.hpp"
#include "skitter/anim/dynamics_batch.hpp"
#include "skitter/anim/dynamics_coefficients.hpp"
#include "skitter/anim/dynamics_params.hpp"
#include "skitter/anim/error.hpp"
#include "skitter/anim/fabrik.hpp"
#include "skitter/anim/gait.hpp"
#include "skitter/anim/landing_prediction.hpp"
#include "skitter/anim/leg_chain.hpp"
#include "skitter/anim/leg_fix.hpp"
#include "skitter/anim/locomotion_systems.hpp"
#include "skitter/anim/plane_fit.hpp"
#include "skitter/anim/rotation_dynamics.hpp"
#include "skitter/anim/second_order_dynamics.hpp"
#include "skitter/anim/spider.hpp"
#include "skitter/anim/spider_body.hpp"
#include "skitter/anim/spider_config.hpp"
#include "skitter/anim/spider_controller.hpp"
#include "skitter/anim/spider_pose_blend.hpp"
#include "skitter/anim/spider_rig.hpp"
#include "skitter/anim/step_arc.hpp"
#include "skitter/anim/surface_locomotion.hpp"
#include "skitter/anim/two_bone_ik.hpp"

/// Procedural animation: dynamics that make the body lag, overshoot and settle, legs that find
/// footholds and step on their own, and IK that poses them.
namespace skitter::anim {}
