// The block library: every block type, by kind (the folder of blocks/ its .cpp is in). Adding a block is a
// declaration of its <name>_info() here and its name in its kind's list.
#include <vector>

#include "blocks/framework/registry.hpp"

namespace blocksim {

// Each defined in its block's .cpp, blocks/<kind>/<name>.cpp.
BlockInfo constant_info(), step_info(), ramp_info(), sine_info(), pulse_info(), clock_info(), noise_info(),
    piecewise_info(), signal_generator_info(), chirp_info(), from_file_info(), jtraj_info(), mstraj_info(),
    ctraj_info();
BlockInfo gain_info(), sum_info(), product_info(), mux_info(), demux_info(), saturation_info(), abs_info(),
    function_info(), quantizer_info(), lookup_1d_info(), min_max_info(), lookup_2d_info();
BlockInfo relay_info(), dead_zone_info(), hit_crossing_info(), sign_info(), switch_info(),
    coulomb_friction_info();
BlockInfo relational_operator_info(), logical_operator_info();
BlockInfo integrator_info(), transfer_fcn_info(), state_space_info(), derivative_info(), zero_pole_info(),
    transport_delay_info(), variable_transport_delay_info();
BlockInfo unit_delay_info(), zero_order_hold_info(), discrete_integrator_info(), delay_info(),
    rate_limiter_info(), discrete_derivative_info(), discrete_transfer_fcn_info(), discrete_filter_info(),
    discrete_state_space_info(), discrete_zero_pole_info(), memory_info();
BlockInfo scope_info(), terminator_info();
BlockInfo robot_dynamics_info(), robot_fk_info(), robot_ik_info(), robot_inverse_dynamics_info();
BlockInfo pid_info(), pid_controller_info(), smc_info(), ismc_info(), computed_torque_info();

// blocks/structure/register.cpp: subsystem, inport, outport.
void register_structure_blocks(Registry& r);

namespace {

struct Kind {
  const char* name;
  std::vector<BlockInfo (*)()> infos;
};

}  // namespace

const Registry& builtin_registry() {
  static const Registry registry = [] {
    const Kind kinds[] = {
        {"sources",
         {constant_info, step_info, ramp_info, sine_info, pulse_info, clock_info, noise_info, piecewise_info,
          signal_generator_info, chirp_info, from_file_info, jtraj_info, mstraj_info, ctraj_info}},
        {"math",
         {gain_info, sum_info, product_info, mux_info, demux_info, saturation_info, abs_info, function_info,
          quantizer_info, lookup_1d_info, min_max_info, lookup_2d_info}},
        {"discontinuities",
         {relay_info, dead_zone_info, hit_crossing_info, sign_info, switch_info, coulomb_friction_info}},
        {"logic", {relational_operator_info, logical_operator_info}},
        {"continuous",
         {integrator_info, transfer_fcn_info, state_space_info, derivative_info, zero_pole_info,
          transport_delay_info, variable_transport_delay_info}},
        {"discrete",
         {unit_delay_info, zero_order_hold_info, discrete_integrator_info, delay_info, rate_limiter_info,
          discrete_derivative_info, discrete_transfer_fcn_info, discrete_filter_info,
          discrete_state_space_info, discrete_zero_pole_info, memory_info}},
        {"sinks", {scope_info, terminator_info}},
        {"robot", {robot_dynamics_info, robot_fk_info, robot_ik_info, robot_inverse_dynamics_info}},
        {"control", {pid_info, pid_controller_info, smc_info, ismc_info, computed_torque_info}},
    };
    Registry r;
    for (const Kind& kind : kinds) {
      for (auto* info : kind.infos) r.add(kind.name, info());
    }
    register_structure_blocks(r);
    return r;
  }();
  return registry;
}

}  // namespace blocksim
