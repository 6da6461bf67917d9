#pragma once
// robot_dynamics: the plant. States q, q̇ of an n-joint chain; q̈ = M(q)⁻¹ (τ_applied + τ_dist − C(q,q̇)q̇ − g(q) − F(q̇)),
// τ_applied = clamp(τ, −τ_max, τ_max) by the robot file's drive limits (none with ideal: true); q_enc is q as the
// encoders report it.
#include "blocks/framework/registry.hpp"

namespace blocksim {
BlockInfo robot_dynamics_info();
}
