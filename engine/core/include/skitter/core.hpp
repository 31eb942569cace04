#pragma once
/// @file
/// Everything in skitter::core, the module every other one builds on: the ECS (entities,
/// sparse-set component storage, views, the registry, the system schedule), the fixed-step clock,
/// math helpers, a seeded generator, the state hash used for determinism checks, the worker pool
/// for data-parallel passes, output files written whole or not at all, the root error type and the
/// quoting of echoed input. Link `skitter::core`.

#include "skitter/version.hpp"

#include "skitter/core/atomic_file.hpp"
#include "skitter/core/component_storage.hpp"
#include "skitter/core/entity.hpp"
#include "skitter/core/error.hpp"
#include "skitter/core/fixed_step_clock.hpp"
#include "skitter/core/math.hpp"
#include "skitter/core/quote.hpp"
#include "skitter/core/registry.hpp"
#include "skitter/core/split_mix64.hpp"
#include "skitter/core/state_hash.hpp"
#include "skitter/core/system_schedule.hpp"
#include "skitter/core/view.hpp"
#include "skitter/core/worker_pool.hpp"

/// The ECS, the fixed-step clock and the math the other modules share.
namespace skitter::core {}
